#pragma once
// The results table of a sweep: a CSV with one row per run. Rows are
// appended (and flushed) as runs finish, so a killed sweep keeps every
// finished run; `--resume` reads them back and skips their run ids. When
// the sweep is done the table is rewritten in run-id order (to a temporary
// file, then renamed: never a torn table), so the same sweep gives the same
// file whatever order, threads or processes the runs finished on.

#include <cstdio>
#include <functional>
#include <map>
#include <string>

namespace msim {

class SweepTable {
 public:
  enum class Existing { Refuse, Resume, Overwrite };
  // Opens `path` before any run. A table already there is refused, resumed
  // (its header must be `header`; each row's parameter cells must be
  // `expected_cells(id)`; a torn last line is dropped) or overwritten.
  // Throws ModelError for a table of another sweep, OutputError when it
  // cannot be written.
  SweepTable(std::string path, std::string header, Existing existing, long run_count,
             const std::function<std::string(long)>& expected_cells);
  ~SweepTable();
  // The constructor's refusal of an existing table, checked early (before
  // the sweep's checks, which may take a while): throws ModelError.
  static void refuse_existing(const std::string& path, Existing existing);
  SweepTable(const SweepTable&) = delete;
  SweepTable& operator=(const SweepTable&) = delete;

  bool has(long id) const { return rows_.count(id) > 0; }
  long size() const { return static_cast<long>(rows_.size()); }
  // Rows read back from the file when resuming.
  long resumed() const { return resumed_; }
  // Appends run id's row; OutputError when the write fails.
  void append(long id, const std::string& line);
  // Rewrites the table in run-id order; OutputError when it cannot.
  void finish();

 private:
  void write_sorted();
  std::string path_;
  std::string header_;
  std::FILE* file_ = nullptr;
  std::map<long, std::string> rows_;
  long resumed_ = 0;
};

}  // namespace msim
