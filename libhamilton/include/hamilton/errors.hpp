#pragma once
// Exceptions are for invalid input and API misuse only; numerical outcomes
// (a step that did not converge) are returned as a StepStatus.

#include <stdexcept>
#include <string>

namespace hamilton {

/// Bad input a user can fix: the message names what to fix.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A model file could not be read or interpreted; what() is one line,
/// "FILE:LINE:COLUMN: FIELD: reason".
class ModelFileError : public ModelError {
 public:
  /// `line` and `column` 1-based; 0 when the position is not known.
  ModelFileError(std::string file, int line, int column, std::string field, std::string reason);
  const std::string& file() const { return file_; }      ///< the model file's path
  int line() const { return line_; }                     ///< 1-based, 0 unknown
  int column() const { return column_; }                 ///< 1-based, 0 unknown
  const std::string& field() const { return field_; }    ///< e.g. "bodies[2].mass"
  const std::string& reason() const { return reason_; }  ///< the message without its location

 private:
  std::string file_;
  int line_;
  int column_;
  std::string field_;
  std::string reason_;
};

/// An output file could not be written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hamilton
