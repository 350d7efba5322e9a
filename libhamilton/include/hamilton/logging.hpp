#pragma once
// One named spdlog logger ("hamilton") for the whole library, so that a host
// application can redirect or silence it: spdlog::get("hamilton").

#include <spdlog/logger.h>

#include <memory>

namespace hamilton {

std::shared_ptr<spdlog::logger> logger();

}  // namespace hamilton
