#include "sweep_table.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hamilton/errors.hpp"

namespace msim {

namespace {

[[noreturn]] void output_error(const std::string& path, const std::string& what) {
  throw hamilton::OutputError(path + ": " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

SweepTable::SweepTable(std::string path, std::string header, Existing existing, long run_count,
                       const std::function<std::string(long)>& expected_cells)
    : path_(std::move(path)), header_(std::move(header)) {
  refuse_existing(path_, existing);
  std::error_code ec;
  const bool exists = std::filesystem::exists(path_, ec);
  if (exists && existing == Existing::Resume) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) output_error(path_, "cannot read the results table to resume it");
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    std::size_t pos = 0;
    int line_no = 0;
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) break;  // a torn last row: its run runs again
      const std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      const std::string where = path_ + ":" + std::to_string(line_no) + ": ";
      if (line_no == 1) {
        if (line != header_)
          throw hamilton::ModelError(where +
                                     "the table's columns are not this sweep's (another sweep "
                                     "file, or it changed): expected '" +
                                     header_ + "'");
        continue;
      }
      char* stop = nullptr;
      const long id = std::strtol(line.c_str(), &stop, 10);
      if (stop == line.c_str() || *stop != ',' || id < 0 || id >= run_count)
        throw hamilton::ModelError(where + "not a row of this sweep (run ids are 0 to " +
                                   std::to_string(run_count - 1) + ")");
      const std::string cells = expected_cells(id);
      if (line.compare(static_cast<std::size_t>(stop + 1 - line.c_str()), cells.size(), cells) != 0)
        throw hamilton::ModelError(where + "run " + std::to_string(id) +
                                   " has other parameter values than this sweep's (" + cells +
                                   "): the table is from another sweep");
      if (!rows_.emplace(id, line).second)
        throw hamilton::ModelError(where + "run " + std::to_string(id) + " is there twice");
    }
    resumed_ = static_cast<long>(rows_.size());
    if (line_no == 0) {  // empty, or only a torn header: start afresh
      existing = Existing::Overwrite;
    } else {
      write_sorted();  // without the torn tail, so that appending starts on a fresh line
      file_ = std::fopen(path_.c_str(), "ab");
      if (!file_) output_error(path_, "cannot append to the results table");
      return;
    }
  }
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) output_error(path_, "cannot write the results table");
  const std::string h = header_ + "\n";
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size() || std::fflush(file_) != 0)
    output_error(path_, "write failed");
}

void SweepTable::refuse_existing(const std::string& path, Existing existing) {
  std::error_code ec;
  if (existing == Existing::Refuse && std::filesystem::exists(path, ec))
    throw hamilton::ModelError(path +
                               ": the results table exists; --resume continues it, --overwrite "
                               "starts it again");
}

SweepTable::~SweepTable() {
  if (file_) std::fclose(file_);
}

void SweepTable::append(long id, const std::string& line) {
  const std::string l = line + "\n";
  // One write per row and a flush: a kill leaves at most one torn row.
  if (std::fwrite(l.data(), 1, l.size(), file_) != l.size() || std::fflush(file_) != 0)
    output_error(path_, "write failed");
  rows_.emplace(id, line);
}

void SweepTable::write_sorted() {
  const std::string tmp = path_ + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) output_error(tmp, "cannot write");
  bool ok = std::fputs((header_ + "\n").c_str(), f) >= 0;
  for (const auto& [id, line] : rows_)
    ok = ok && std::fwrite(line.data(), 1, line.size(), f) == line.size() &&
         std::fputc('\n', f) != EOF;
  ok = std::fflush(f) == 0 && ok;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    output_error(tmp, "write failed");
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) output_error(path_, "cannot replace");
}

void SweepTable::finish() {
  if (file_) {
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok) output_error(path_, "write failed");
  }
  write_sorted();
}

}  // namespace msim
