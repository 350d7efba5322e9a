#include "gnuplot.hpp"

#include <cstdlib>
#include <filesystem>

namespace msim {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}
}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool run_gnuplot(const std::string& script_path, std::string* error) {
  const std::filesystem::path p(script_path);
  const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
  const std::string cmd =
      "cd " + quoted(dir) + " && gnuplot " + quoted(p.filename().string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 && error) *error = "gnuplot exited with status " + std::to_string(rc);
  return rc == 0;
}

}  // namespace msim
