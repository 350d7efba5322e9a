#pragma once
// An output file whose every write, flush and close is checked: a full disk
// (or /dev/full) is an OutputError naming the file and the system's reason,
// never a silently short file. The CSV writers and the command line's JSON
// summary write through it.

#include <cstdio>
#include <string>
#include <string_view>

namespace hamilton {

class OutputFile {
 public:
  /// Opens (truncates) `path` for writing; "-" is stdout (never closed).
  /// `what` says what the file holds, for messages ("the CSV trajectory").
  /// Throws OutputError "PATH: cannot write WHAT (reason)".
  OutputFile(std::string path, std::string what);
  /// Closes without checking (after an error, or when close() was not called).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends `text`; throws OutputError "PATH: write failed (reason)".
  void write(std::string_view text);
  /// Flushes and closes (stdout: flushes); throws OutputError as write().
  /// Further writes are errors; a second close() does nothing.
  void close();
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(int error);
  std::string path_, what_;
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;
};

}  // namespace hamilton
