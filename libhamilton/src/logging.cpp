#include "hamilton/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace hamilton {

std::shared_ptr<spdlog::logger> logger() {
  // Created once, thread-safe (C++ static initialisation); a host that
  // registered its own "hamilton" logger first keeps it.
  static const std::shared_ptr<spdlog::logger> instance = [] {
    if (auto existing = spdlog::get("hamilton")) return existing;
    auto l = spdlog::stderr_color_mt("hamilton");
    l->set_pattern("[%l] %v");
    return l;
  }();
  return instance;
}

}  // namespace hamilton
