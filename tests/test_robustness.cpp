// Nothing lost, nothing silently wrong, in the library: step counts that
// cannot be formed are refused and a non-dividing duration ends on a
// shortened step, times come from the step index, every write is checked,
// and hostile model files (syntax, magnitudes, merge keys, DTDs, devices,
// invalid UTF-8, sizes) get a one-line reason at their field. The command
// line's side (signals, exit codes) is in test_cli.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "hamilton/errors.hpp"
#include "hamilton/output_file.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/model_error.hpp"
#include "support/temp_directory.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;

const std::string kBowl = HAMILTON_MODELS_DIR "/bowl.yaml";

using testing::error_of;

std::string file_error_of(const std::string& path) {
  try {
    load_model(path);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelFileError for " << path;
  return "";
}

std::string particle(const std::string& mass, const std::string& gravity = "-9.81",
                     const std::string& name = "p") {
  return "bodies:\n  - name: " + name + "\n    type: particle\n    mass: " + mass +
         "\n    position: [0, 0, 0]\neffects:\n  - type: gravity\n    acceleration: [0, 0, " +
         gravity + "]\n";
}

// ------------------------------------------------------------ step counts

TEST(StepCount, CeilingWithWholeRatiosKeptWhole) {
  EXPECT_EQ(step_count(1e-3, 5.0), 5000);
  EXPECT_EQ(step_count(0.1, 0.3), 3);  // 0.3 / 0.1 = 2.9999999999999996: whole
  EXPECT_EQ(step_count(0.3, 1.0), 4);  // the last step 0.1 s
  EXPECT_EQ(step_count(0.4, 1.0), 3);  // 2.5 steps: the last one 0.2 s, not 0.6 s
  EXPECT_EQ(step_count(1.0, 1.0), 1);
}

TEST(StepCount, RefusesWhatCannotBeARun) {
  const auto reason = [](double dt, double duration) {
    try {
      step_count(dt, duration);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(reason(10.0, 1.0), HasSubstr("longer than the duration"));
  EXPECT_THAT(reason(1e-20, 1.0), HasSubstr("more than a run can take"));
  EXPECT_THAT(reason(1e-3, 1e19), HasSubstr("more than a run can take"));
  EXPECT_THAT(reason(1e-310, 1.0), HasSubstr("more than a run can take"));
  EXPECT_THAT(reason(1e-300, 1e308), HasSubstr("more than a run can take"));
  EXPECT_THAT(reason(0.0, 1.0), HasSubstr("the step dt must be a positive finite"));
  EXPECT_THAT(reason(std::nan(""), 1.0), HasSubstr("the step dt must be"));
  EXPECT_THAT(reason(1e-3, -1.0), HasSubstr("the duration must be"));
  EXPECT_THAT(reason(1e-3, INFINITY), HasSubstr("the duration must be"));
}

struct Times final : Observer {
  std::vector<double> t;
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    t.push_back(s.t);
  }
};

// The step times are the grid k dt, not a sum of dt's (which drifts: after
// 1000 additions of 0.1 the sum is 99.9999999999986), and a duration dt
// does not divide ends on a shortened step.
TEST(StepCount, TimesFromTheIndexAndTheLastStepShortened) {
  Model model = load_model(kBowl);
  for (const auto& [dt, duration] : {std::pair{0.1, 100.0}, std::pair{0.3, 1.0}}) {
    std::unique_ptr<Scheme> scheme = make_scheme(model.system, SchemeSpec{});
    RunOptions o;
    o.dt = dt;
    o.duration = duration;
    Times times;
    const RunSummary s = simulate(model.system, *scheme, model.initial.state, o, &times);
    ASSERT_TRUE(s.completed) << s.failure->reason;
    const long n = static_cast<long>(std::ceil(duration / dt - 1e-9));
    ASSERT_EQ(static_cast<long>(times.t.size()), n);
    for (long k = 1; k < n; ++k) EXPECT_EQ(times.t[k - 1], static_cast<double>(k) * dt) << k;
    EXPECT_EQ(times.t.back(), duration);
  }
  double sum = 0.0;
  for (int k = 0; k < 1000; ++k) sum += 0.1;
  EXPECT_NE(sum, 100.0);  // what the index avoids
}

TEST(StepCount, YamlRefusesAtTheField) {
  const std::string base = particle("1.0");
  EXPECT_THAT(error_of(base + "simulation: {dt: 1.0, duration: 0.5}\n"),
              HasSubstr("simulation.dt: the step dt = 1 s is longer than the duration 0.5 s"));
  EXPECT_THAT(error_of(base + "simulation: {dt: 1e-14, duration: 1e14}\n"),
              HasSubstr("simulation.dt: duration 1e+14 s / dt 1e-14 s = 1e+28 steps is more"));
  EXPECT_THAT(error_of(base + "simulation: {dt: 1e-300, duration: 1}\n"),
              HasSubstr("simulation.dt: 1e-300 is below the smallest positive magnitude"));
}

// The polish is a linear solve like the others: a step never reports more
// than max_iterations (the bowl at dt 1 ms converges in 2 solves, the
// second a chord step at round-off).
TEST(StepCount, NewtonIterationsStayWithinTheCap) {
  Model model = load_model(kBowl);
  for (const int cap : {2, 3, 25}) {
    SchemeSpec spec;
    spec.newton.max_iterations = cap;
    std::unique_ptr<Scheme> scheme = make_scheme(model.system, spec);
    RunOptions o;
    o.duration = 0.1;
    const RunSummary s = simulate(model.system, *scheme, model.initial.state, o);
    ASSERT_TRUE(s.completed) << cap << ": " << s.failure->reason;
    EXPECT_LE(s.newton_iterations_max, cap) << cap;
  }
}

// ------------------------------------------------------- checked writes

TEST(OutputFile, FullDiskIsAnErrorNamingTheFile) {
  OutputFile f("/dev/full", "the test output");
  std::string what;
  try {
    for (int i = 0; i < 100; ++i) f.write(std::string(1000, 'x'));  // past the buffer
    f.close();
  } catch (const OutputError& e) {
    what = e.what();
  }
  EXPECT_THAT(what, HasSubstr("/dev/full: writing the test output failed (No space left"));
}

TEST(OutputFile, FlushAtCloseIsChecked) {
  OutputFile f("/dev/full", "the test output");
  f.write("a short line that stays in the buffer\n");
  EXPECT_THROW(f.close(), OutputError);
}

TEST(OutputFile, UnopenablePathFailsAtOnce) {
  try {
    OutputFile f("/nonexistent/dir/x.csv", "the CSV trajectory");
    ADD_FAILURE() << "opened";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/x.csv: cannot write the CSV trajectory"));
  }
}

// ------------------------------------------------- reasons at the cause

TEST(HostileFiles, UnterminatedQuoteIsASyntaxErrorAtTheQuote) {
  EXPECT_THAT(error_of("name: \"abc\nbodies:\n  - name: p\n"),
              HasSubstr("bad.yaml:1:7: YAML syntax error: the string quoted with \" here is "
                        "never closed"));
  EXPECT_THAT(error_of("description: 'it''s\n" + particle("1")),
              HasSubstr("bad.yaml:1:14: YAML syntax error: the string quoted with '"));
  // Closed quotes, escapes and doubled quotes are fine.
  EXPECT_NO_THROW(load_yaml_model_from_string(
      "name: \"a\\\"b\"\ndescription: 'it''s'\n" + particle("1"), "ok.yaml"));
}

TEST(HostileFiles, NonPhysicalMagnitudesAreRefusedAtTheirField) {
  EXPECT_THAT(error_of(particle("1e-320")),
              HasSubstr("bad.yaml:4:11: bodies[0].mass: 9.99989e-321 is below the smallest"));
  EXPECT_THAT(error_of(particle("1e308")),
              HasSubstr("bad.yaml:4:11: bodies[0].mass: 1e+308 is beyond the magnitudes"));
  EXPECT_THAT(error_of(particle("1", "-1e308")),
              HasSubstr("bad.yaml:8:26: effects[0].acceleration[2]: -1e+308 is beyond"));
  EXPECT_NO_THROW(load_yaml_model_from_string(particle("1e-15", "-1e15"), "ok.yaml"));
}

TEST(HostileFiles, MergeKeysAreRefusedByName) {
  EXPECT_THAT(error_of("base: &b {type: particle, mass: 1.0}\nbodies:\n  - <<: *b\n"
                       "    name: p\n    position: [0, 0, 0]\n"),
              HasSubstr("bad.yaml:3:5: bodies[0]: YAML merge keys ('<<: *anchor') are not "
                        "supported"));
}

TEST(HostileFiles, InvalidUtf8InANameIsRefusedWithItsByte) {
  EXPECT_THAT(error_of(particle("1", "-9.81", "par\xfft")),
              HasSubstr("bad.yaml:2:11: bodies[0].name: not valid UTF-8: byte 3 (0xff)"));
  EXPECT_THAT(error_of("name: ab\xc3\n" + particle("1")),
              HasSubstr("bad.yaml:1:7: name: not valid UTF-8: byte 2 (0xc3)"));
}

TEST(HostileFiles, DtdsAndEntitiesInAUrdfAreRefusedWithTheLine) {
  const testing::TempDirectory d("robust_dtd");
  d.write("e.urdf",
          "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n"
          "  <!ENTITY m \"1\">\n]>\n<robot name=\"r\"><link name=\"a\"/>"
          "</robot>\n");
  EXPECT_THAT(file_error_of((d / "e.urdf").string()),
              HasSubstr("e.urdf:2:1: DOCTYPE declarations are not accepted in a URDF"));
}

TEST(HostileFiles, UrdfMassOutOfRangeIsRefusedAtTheLink) {
  const testing::TempDirectory d("robust_urdf_mass");
  d.write("m.urdf",
          "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"arm\"><inertial><mass "
          "value=\"1e-320\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
          "iyz=\"0\"/></inertial></link>\n  <joint name=\"j\" type=\"continuous\"><parent "
          "link=\"base\"/><child link=\"arm\"/></joint>\n</robot>\n");
  EXPECT_THAT(file_error_of((d / "m.urdf").string()),
              HasSubstr("m.urdf:3:3: link 'arm': mass 9.99989e-321 is below the smallest"));
}

TEST(HostileFiles, ModelAndIncludeThatAreNotRegularFiles) {
  const testing::TempDirectory d("robust_special");
  std::filesystem::create_directories(d / "robot.urdf");
  EXPECT_THAT(file_error_of((d / "robot.urdf").string()),
              HasSubstr("cannot read model file (it is a directory)"));
  d.write("dir.yaml", "include:\n  urdf: robot.urdf\n");
  EXPECT_THAT(file_error_of((d / "dir.yaml").string()),
              HasSubstr("dir.yaml:2:9: include.urdf: '" + (d / "robot.urdf").string() +
                        "' cannot be included: it is a directory, not a URDF file"));
  d.write("dev.yaml", "include:\n  urdf: /dev/zero\n");
  EXPECT_THAT(file_error_of((d / "dev.yaml").string()),
              HasSubstr("'/dev/zero' cannot be included: it is a device"));
}

// A warning that given values moved says which coordinate moved most and
// which row was most violated (z = 0.7 m given where the bowl has 0.5 m).
TEST(HostileFiles, MovedInitialConditionsNameTheCoordinateAndTheRow) {
  std::string text = particle("1");
  text +=
      "joints:\n  - name: bowl\n    type: point_on_surface\n    body: p\n"
      "    surface: {type: paraboloid, a: 0.5}\n";
  const std::string moved = text.replace(text.find("[0, 0, 0]"), 9, "[1, 0, 0.7]");
  const Model m = load_yaml_model_from_string(moved, "moved.yaml");
  EXPECT_EQ(m.consistency.most_moved_position, "p.z");
  EXPECT_THAT(m.consistency.worst_row, HasSubstr("joint 'bowl'"));
  EXPECT_THAT(m.consistency.where_moved(), HasSubstr("most: 'p.z'"));
}

// ----------------------------------------------------------- size limits

TEST(SizeLimits, FileLargerThanTheLimitIsRefusedBeforeReading) {
  const testing::TempDirectory d("robust_size");
  const auto path = d.write("big.yaml", "bodies:\n");
  std::filesystem::resize_file(path, 17u * 1024 * 1024);  // sparse: no 17 MB written
  EXPECT_THAT(file_error_of(path.string()),
              HasSubstr("has 17825792 bytes, more than the 16 MiB a model file may have"));
}

TEST(SizeLimits, NodeLimitCountsAliasesAsWhatTheyStandFor) {
  // 10^8 values through 8 levels of aliases, in a few hundred bytes.
  std::ostringstream s;
  s << "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= 7; ++i) {
    s << "a" << i << ": &a" << i << " [";
    for (int k = 0; k < 10; ++k) s << (k ? ", " : "") << "*a" << i - 1;
    s << "]\n";
  }
  s << particle("1");
  EXPECT_THAT(error_of(s.str()), HasSubstr("holds more than 1000000 YAML nodes"));
}

TEST(SizeLimits, LongListIsRefusedAtTheNodePastTheLimit) {
  std::string text = "bodies:\n  - name: p\n    type: particle\n    mass: 1\n    position: [";
  text.reserve(text.size() + 2'100'000);
  for (int i = 0; i < 1'000'001; ++i) text += "0,";
  text += "0]\n";
  EXPECT_THAT(error_of(text), HasSubstr("bad.yaml:5:2000000: the document holds more than"));
}

TEST(SizeLimits, BodiesBeyondTheLimitAreRefusedAtTheList) {
  std::string text = "bodies:\n";
  for (int i = 0; i <= 10'000; ++i)
    text +=
        "  - {name: b" + std::to_string(i) + ", type: particle, mass: 1, position: [0, 0, 0]}\n";
  EXPECT_THAT(error_of(text),
              HasSubstr("bad.yaml:2:3: bodies: lists 10001 entries, more than the 10000"));
}

}  // namespace
}  // namespace hamilton
