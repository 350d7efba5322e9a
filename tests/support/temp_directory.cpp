#include "support/temp_directory.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace hamilton::testing {
namespace {
std::atomic<int> made{0};  // tells apart the directories one process makes
}

TempDirectory::TempDirectory(const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            ("hamilton_test_" + name + "_" + std::to_string(getpid()) + "_" +
             std::to_string(made++))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDirectory::~TempDirectory() {
  std::error_code ignored;  // a destructor must not throw; a leftover is harmless
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TempDirectory::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path p = path_ / name;
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write the test file " + p.string());
  return p;
}

}  // namespace hamilton::testing
