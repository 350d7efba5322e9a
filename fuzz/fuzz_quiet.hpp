#pragma once
// The loaders log warnings for inputs they accept (projected initial
// conditions, unmodelled URDF tags); while fuzzing that is noise and time.

#include <spdlog/spdlog.h>

#include "hamilton/logging.hpp"

namespace hamilton::fuzz {

inline bool silence_logging() {
  logger()->set_level(spdlog::level::off);
  return true;
}

}  // namespace hamilton::fuzz
