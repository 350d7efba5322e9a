#include "hamilton/output_file.hpp"

#include <cerrno>
#include <cstring>

#include "hamilton/errors.hpp"

namespace hamilton {

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  if (path_ == "-") {
    file_ = stdout;
    is_stdout_ = true;
    return;
  }
  errno = 0;
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_)
    throw OutputError(path_ + ": cannot write " + what_ + " (" + std::strerror(errno) + ")");
}

OutputFile::~OutputFile() {
  if (file_ && !is_stdout_) std::fclose(file_);
}

void OutputFile::fail(int error) {
  // The rest of the buffer would fail the same way: drop the stream.
  if (file_ && !is_stdout_) std::fclose(file_);
  file_ = nullptr;
  throw OutputError(path_ + ": writing " + what_ + " failed (" +
                    (error ? std::strerror(error) : "write error") + ")");
}

void OutputFile::write(std::string_view text) {
  if (!file_) throw OutputError(path_ + ": " + what_ + " is closed");
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail(errno);
}

void OutputFile::close() {
  if (!file_) return;
  errno = 0;
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const int error = errno;
  if (is_stdout_) {
    file_ = nullptr;
    if (!flushed) fail(error);
    return;
  }
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  const bool closed = std::fclose(f) == 0;
  if (!flushed) fail(error);
  if (!closed) fail(errno);
}

}  // namespace hamilton
