#include "hamilton/errors.hpp"

#include <sstream>

namespace hamilton {

namespace {
std::string format_location(const std::string& file, int line, int column, const std::string& field,
                            const std::string& reason) {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ':' << line;
  if (column > 0) s << ':' << column;
  s << ": ";
  if (!field.empty()) s << field << ": ";
  s << reason;
  return s.str();
}
}  // namespace

ModelFileError::ModelFileError(std::string file, int line, int column, std::string field,
                               std::string reason)
    : ModelError(format_location(file, line, column, field, reason)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      reason_(std::move(reason)) {}

}  // namespace hamilton
