// The library logs through one named spdlog logger, "hamilton", that a host
// can redirect or silence (hamilton/logging.hpp).

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include "hamilton/logging.hpp"
#include "hamilton/simulation.hpp"

namespace hamilton {
namespace {

TEST(Logging, HostRedirectsAndSilencesTheNamedLogger) {
  // logger() first: it creates and registers the logger (argument order is
  // unspecified, clang evaluates spdlog::get first).
  const auto ours = logger();
  ASSERT_EQ(spdlog::get("hamilton"), ours);
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  auto old_sinks = logger()->sinks();
  logger()->sinks() = {sink};
  // The URDF loader says which URDF features it does not model (the UR5's
  // joint ranges of a turn or more, which a stop cannot hold).
  load_model(HAMILTON_MODELS_DIR "/urdf/ur5_robot.urdf");
  EXPECT_NE(captured.str().find("ur5_robot.urdf"), std::string::npos);

  captured.str("");
  const auto level = logger()->level();
  logger()->set_level(spdlog::level::off);
  load_model(HAMILTON_MODELS_DIR "/urdf/ur5_robot.urdf");
  EXPECT_EQ(captured.str(), "");
  logger()->set_level(level);
  logger()->sinks() = old_sinks;
}

}  // namespace
}  // namespace hamilton
