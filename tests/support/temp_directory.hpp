#pragma once
// A scratch directory for the files a test writes (bad models, outputs of a
// run), fresh and empty when made and removed with the object, so that no
// test sees another's leftovers and /tmp does not fill up.

#include <filesystem>
#include <string>

namespace hamilton::testing {

class TempDirectory {
 public:
  // <tmp>/hamilton_test_<name>_<pid>_<n>: the pid keeps concurrent ctest
  // jobs (and a Release and a sanitizer suite run at once) apart, n the
  // directories of one process.
  explicit TempDirectory(const std::string& name);
  ~TempDirectory();
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the directory.
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes `text` to the file `name` in the directory; returns its path.
  // Throws std::runtime_error naming the file when it cannot be written.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace hamilton::testing
