#include "mesh_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace hamilton {

namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<fs::path> package_roots(const fs::path& model_dir) {
  std::vector<fs::path> roots;
  for (fs::path d = model_dir; !d.empty(); d = d.parent_path()) {
    roots.push_back(d);
    if (d == d.parent_path()) break;
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::istringstream in(env);
    for (std::string entry; std::getline(in, entry, ':');)
      if (!entry.empty()) roots.emplace_back(entry);
  }
  return roots;
}

}  // namespace

std::string resolve_mesh_path(const std::string& name, const std::string& model_source) {
  const fs::path model_dir = fs::absolute(fs::path(model_source)).parent_path();
  const std::string package = "package://", file = "file://";
  if (name.rfind(package, 0) == 0) {
    const std::string rest = name.substr(package.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos) return "";
    const std::string pkg = rest.substr(0, slash), inside = rest.substr(slash + 1);
    for (const fs::path& root : package_roots(model_dir)) {
      if (is_file(root / pkg / inside)) return (root / pkg / inside).string();
      if (root.filename() == pkg && is_file(root / inside)) return (root / inside).string();
    }
    return "";
  }
  const fs::path p = name.rfind(file, 0) == 0 ? fs::path(name.substr(file.size())) : fs::path(name);
  const fs::path found = p.is_absolute() ? p : model_dir / p;
  return is_file(found) ? found.string() : "";
}

}  // namespace hamilton
