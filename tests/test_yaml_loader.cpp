// The YAML model loader: the reference models load with the initial state
// the constraint implies, and every kind of bad input is a ModelFileError
// whose message names the file, the line and the field.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "joints/point_on_surface.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"
#include "support/model_error.hpp"
#include "support/temp_directory.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A valid model; the bad-input tests replace one line of it, so each
// expected "bad.yaml:LINE:" refers to the numbering on the right.
const char* const kBase =
    "bodies:\n"                                  // 1
    "  - name: ball\n"                           // 2
    "    type: particle\n"                       // 3
    "    mass: 1.0\n"                            // 4
    "    position: [1.0, 0.0, free]\n"           // 5
    "    velocity: [0.0, 0.2, free]\n"           // 6
    "joints:\n"                                  // 7
    "  - name: bowl\n"                           // 8
    "    type: point_on_surface\n"               // 9
    "    body: ball\n"                           // 10
    "    surface: {type: paraboloid, a: 0.5}\n"  // 11
    "effects:\n"                                 // 12
    "  - type: gravity\n"                        // 13
    "    acceleration: [0, 0, -9.806555]\n";     // 14

// kBase with line `n` (1-based) replaced by `text` (which may hold several
// lines, or be empty to delete the line).
std::string with_line(int n, const std::string& text) {
  std::istringstream in(kBase);
  std::ostringstream out;
  std::string line;
  for (int i = 1; std::getline(in, line); ++i) {
    if (i != n)
      out << line << '\n';
    else if (!text.empty())
      out << text << '\n';
  }
  return out.str();
}

std::string with_appended(const std::string& text) { return std::string(kBase) + text; }

using testing::error_of;

// ------------------------------------------------------------ good models

TEST(YamlLoader, BowlModelLoadsWithConstraintImpliedInitialState) {
  const Model model = load_yaml_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  EXPECT_EQ(model.name, "bowl");
  EXPECT_FALSE(model.description.empty());
  EXPECT_EQ(model.source, HAMILTON_MODELS_DIR "/bowl.yaml");
  ASSERT_TRUE(model.system.finalized());
  EXPECT_EQ(model.system.coordinate_count(), 3);
  EXPECT_EQ(model.system.constraint_count(), 1);
  ASSERT_EQ(model.system.bodies().size(), 1u);
  EXPECT_EQ(model.system.bodies()[0]->name(), "particle");
  EXPECT_DOUBLE_EQ(model.system.bodies()[0]->mass(), 1.0);

  ASSERT_EQ(model.system.potentials().size(), 1u);
  const auto* gravity = dynamic_cast<const Gravity*>(model.system.potentials()[0].get());
  ASSERT_NE(gravity, nullptr);
  EXPECT_EQ(gravity->name(), "gravity");
  EXPECT_EQ(gravity->acceleration(), Vector3(0.0, 0.0, -9.806555));
  const auto* joint = dynamic_cast<const PointOnSurface*>(model.system.constraints()[0].get());
  ASSERT_NE(joint, nullptr);
  const auto* bowl = dynamic_cast<const Paraboloid*>(&joint->surface());
  ASSERT_NE(bowl, nullptr);
  EXPECT_EQ(bowl->a(), 0.5);
  EXPECT_EQ(bowl->b(), 0.5);

  // z0 = a (x0^2 + y0^2) and w0 = 2a (x0 u0 + y0 v0), solved, not given.
  const double a = 0.5, x = 1.0, y = 0.0, u = 0.0, v = 0.2;
  const State& s = model.initial.state;
  EXPECT_EQ(s.t, 0.0);
  EXPECT_EQ(s.q[0], x);
  EXPECT_EQ(s.q[1], y);
  EXPECT_NEAR(s.q[2], a * (x * x + y * y), 1e-15);
  EXPECT_EQ(s.v[0], u);
  EXPECT_EQ(s.v[1], v);
  EXPECT_NEAR(s.v[2], 2 * a * (x * u + y * v), 1e-15);
  EXPECT_EQ(model.initial.position_free, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(model.initial.velocity_free, (std::vector<bool>{false, false, true}));
  EXPECT_FALSE(model.consistency.moved_given_values());

  EXPECT_EQ(model.simulation.scheme, "endpoint");
  EXPECT_EQ(model.simulation.dt, 0.001);
  EXPECT_EQ(model.simulation.duration, 5.0);
  EXPECT_EQ(model.simulation.energy_scale, 4.9232775);
  EXPECT_EQ(model.simulation.initial_conditions, InconsistentPolicy::Project);
  // The stated energy scale is E0 itself.
  EXPECT_NEAR(model.system.energy(s.q, s.v), model.simulation.energy_scale, 1e-14);
}

TEST(YamlLoader, EllipticBowlUsesBothCurvaturesAndDefaultEnergyScale) {
  const Model model = load_yaml_model(HAMILTON_MODELS_DIR "/bowl_elliptic.yaml");
  const auto* joint = dynamic_cast<const PointOnSurface*>(model.system.constraints()[0].get());
  ASSERT_NE(joint, nullptr);
  const auto* bowl = dynamic_cast<const Paraboloid*>(&joint->surface());
  ASSERT_NE(bowl, nullptr);
  EXPECT_EQ(bowl->a(), 0.5);
  EXPECT_EQ(bowl->b(), 0.3);
  EXPECT_NEAR(model.initial.state.q[2], 0.5, 1e-15);  // a x0^2 + b y0^2
  EXPECT_NEAR(model.initial.state.v[2], 0.0, 1e-15);
  EXPECT_EQ(model.simulation.energy_scale, 0.0);  // |E0|
  EXPECT_EQ(model.simulation.duration, 5.0);
}

TEST(YamlLoader, DefaultsWhenOptionalBlocksAreOmitted) {
  const Model model = load_yaml_model_from_string(kBase, "models/inline.yaml");
  EXPECT_EQ(model.name, "inline");  // the file's stem
  EXPECT_EQ(model.source, "models/inline.yaml");
  const SimulationSettings defaults;
  EXPECT_EQ(model.simulation.scheme, defaults.scheme);
  EXPECT_EQ(model.simulation.dt, defaults.dt);
  EXPECT_EQ(model.simulation.duration, defaults.duration);
  EXPECT_EQ(model.simulation.cvode_method, "adams");
  EXPECT_FALSE(model.simulation.rtol.has_value());
  // b defaults to a; gravity acts on every body; the effect is named after its type.
  const auto* joint = dynamic_cast<const PointOnSurface*>(model.system.constraints()[0].get());
  ASSERT_NE(joint, nullptr);
  EXPECT_EQ(dynamic_cast<const Paraboloid&>(joint->surface()).b(), 0.5);
  EXPECT_EQ(model.system.potentials()[0]->name(), "gravity");
  EXPECT_EQ(model.system.potentials()[0]->bodies().size(), 1u);
}

TEST(YamlLoader, ReadsEverySimulationSetting) {
  const Model model = load_yaml_model_from_string(with_appended("simulation:\n"
                                                                "  scheme: cvode\n"
                                                                "  dt: 0.01\n"
                                                                "  duration: 2\n"
                                                                "  energy_scale: 3.5\n"
                                                                "  initial_conditions: refuse\n"
                                                                "  newton:\n"
                                                                "    max_iterations: 7\n"
                                                                "    residual_tolerance: 1e-12\n"
                                                                "    increment_tolerance: 1e-11\n"
                                                                "    polish: false\n"
                                                                "    divergence_factor: 1e6\n"
                                                                "  cvode_method: bdf\n"
                                                                "  ida_form: ggl\n"
                                                                "  rtol: 1e-8\n"
                                                                "  atol: 1e-10\n"),
                                                  "good.yaml");
  const SimulationSettings& s = model.simulation;
  EXPECT_EQ(s.scheme, "cvode");
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.duration, 2.0);
  EXPECT_EQ(s.energy_scale, 3.5);
  EXPECT_EQ(s.initial_conditions, InconsistentPolicy::Refuse);
  EXPECT_EQ(s.newton.max_iterations, 7);
  EXPECT_EQ(s.newton.residual_tolerance, 1e-12);
  EXPECT_EQ(s.newton.increment_tolerance, 1e-11);
  EXPECT_FALSE(s.newton.polish);
  EXPECT_EQ(s.newton.divergence_factor, 1e6);
  EXPECT_EQ(s.cvode_method, "bdf");
  EXPECT_EQ(s.ida_form, "ggl");
  EXPECT_EQ(s.rtol, 1e-8);
  EXPECT_EQ(s.atol, 1e-10);
}

TEST(YamlLoader, InconsistentGivenValuesAreProjectedWithAWarning) {
  auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(8);
  logger()->sinks().push_back(sink);
  const Model model =
      load_yaml_model_from_string(with_line(5, "    position: [1.0, 0.0, 0.4]"), "moved.yaml");
  logger()->sinks().pop_back();

  EXPECT_TRUE(model.consistency.moved_given_values());
  EXPECT_GT(model.consistency.position_moved, 0.0);
  const Vector& q = model.initial.state.q;
  EXPECT_NEAR(q[2] - 0.5 * (q[0] * q[0] + q[1] * q[1]), 0.0, 1e-13);
  const auto lines = sink->last_formatted();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("moved.yaml: initial conditions moved"));
  EXPECT_THAT(lines[0], HasSubstr(" m/s"));
}

TEST(YamlLoader, RefusedProjectionIsAnErrorAtThePolicy) {
  const std::string msg = error_of(with_line(5, "    position: [1.0, 0.0, 0.4]") +
                                   "simulation:\n  initial_conditions: refuse\n");
  EXPECT_THAT(msg, StartsWith("bad.yaml:16:23: simulation.initial_conditions: "));
  EXPECT_THAT(msg, HasSubstr("violate the constraints"));
}

TEST(YamlLoader, LoadModelDispatchesOnTheExtension) {
  EXPECT_EQ(load_model(HAMILTON_MODELS_DIR "/bowl.yaml").system.coordinate_count(), 3);
  try {
    load_model("robot.urdf");  // dispatched to the URDF importer, which names the file
    FAIL() << "missing URDF accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), StartsWith("robot.urdf: cannot read model file"));
  }
  try {
    load_model("notes.txt");
    FAIL() << ".txt accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), StartsWith("notes.txt: "));
    EXPECT_THAT(e.what(), HasSubstr("'.txt'"));
  }
}

// ------------------------------------------------------------- file access

TEST(YamlLoaderFiles, ErrorInARealFileNamesItsPathAndLine) {
  const testing::TempDirectory dir("loader_real_file");
  const std::string path = dir.write("heavy.yaml", with_line(4, "    mass: heavy")).string();
  try {
    load_model(path);
    FAIL() << "bad mass accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), StartsWith(path + ":4:11: bodies[0].mass: expected a number"));
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 11);
    EXPECT_EQ(e.field(), "bodies[0].mass");
  }
}

TEST(YamlLoaderFiles, MissingFileSaysItCannotBeRead) {
  const testing::TempDirectory dir("loader_missing");
  const std::string path = (dir / "nowhere.yaml").string();
  try {
    load_yaml_model(path);
    FAIL() << "missing file accepted";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot read model file (No such file or directory)");
  }
}

// -------------------------------------------------------------- bad input

TEST(YamlLoaderErrors, SyntaxErrorHasTheParserPosition) {
  const std::string msg = error_of(with_line(5, "    position: [1.0, 0.0, free"));
  EXPECT_THAT(msg, StartsWith("bad.yaml:6:"));
  EXPECT_THAT(msg, HasSubstr("YAML syntax error: "));
  EXPECT_THAT(error_of("bodies:\n  - name: a\n   type: particle\n"), StartsWith("bad.yaml:3:"));
}

TEST(YamlLoaderErrors, OnlyOneDocumentPerFile) {
  EXPECT_THAT(error_of(with_appended("---\nbodies: []\n")),
              AllOf(StartsWith("bad.yaml:16:1: "), HasSubstr("one YAML document")));
}

// yaml-cpp's LoadAll never returns on a ',' outside any collection (found by
// fuzz/fuzz_yaml_loader): the loader must answer at once, with a location.
TEST(YamlLoaderErrors, AStrayCommaAtTheTopIsAnErrorNotAHang) {
  EXPECT_THAT(error_of(",\n"), AllOf(StartsWith("bad.yaml:1:1: "), HasSubstr("stray ','")));
  EXPECT_THAT(error_of("name: x\n,bodies:\n  - name: a\n"), StartsWith("bad.yaml:2:1: "));
}

// Every input the fuzzers found a crash, hang or leak with (fuzz/regressions)
// must now load or be refused with a ModelError.
TEST(FuzzRegressions, EveryFoundInputIsLoadedOrRefused) {
  const std::filesystem::path root = std::filesystem::path(HAMILTON_MODELS_DIR) / ".." / "fuzz";
  int inputs = 0;
  for (const char* kind : {"yaml", "urdf"}) {
    for (const auto& entry : std::filesystem::directory_iterator(root / "regressions" / kind)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      ++inputs;
      try {
        if (std::string(kind) == "yaml")
          load_yaml_model_from_string(text.str(), HAMILTON_MODELS_DIR "/fuzz.yaml");
        else
          load_urdf_model_from_string(text.str(), "fuzz.urdf");
      } catch (const ModelError&) {
        // refused: what bad input must get
      }
    }
  }
  EXPECT_GT(inputs, 0);
}

TEST(YamlLoaderErrors, EmptyDocumentOrNotAMap) {
  EXPECT_THAT(error_of("# nothing here\n"), HasSubstr("bad.yaml:1:1: the model is empty"));
  EXPECT_THAT(error_of("- a\n- b\n"), HasSubstr("bad.yaml:1:1: expected a map"));
}

TEST(YamlLoaderErrors, UnknownKeySuggestsTheClosestKnownOne) {
  EXPECT_EQ(error_of(with_line(6, "    velocty: [0.0, 0.2, free]")),
            "bad.yaml:6:5: bodies[0].velocty: unknown key; did you mean 'velocity'?");
  EXPECT_EQ(error_of(with_appended("simulaton:\n  dt: 0.01\n")),
            "bad.yaml:15:1: simulaton: unknown key; did you mean 'simulation'?");
  EXPECT_EQ(error_of(with_appended("simulation:\n  newton: {max_iter: 3}\n")),
            "bad.yaml:16:12: simulation.newton.max_iter: unknown key; did you mean "
            "'max_iterations'?");
  EXPECT_THAT(error_of(with_line(11, "    surface: {type: paraboloid, a: 0.5, c: 1}")),
              StartsWith("bad.yaml:11:41: joints[0].surface.c: unknown key; expected one of "
                         "'type', 'a', 'b'"));
}

TEST(YamlLoaderErrors, UnknownKeyFarFromAnyKnownKeyListsTheKnownOnes) {
  const std::string msg = error_of(with_line(3, "    type: particle\n    colour: red"));
  EXPECT_THAT(msg, StartsWith("bad.yaml:4:5: bodies[0].colour: unknown key; expected one of "));
  EXPECT_THAT(msg, HasSubstr("'mass'"));
}

TEST(YamlLoaderErrors, DuplicateKey) {
  EXPECT_EQ(error_of(with_line(4, "    mass: 1.0\n    mass: 2.0")),
            "bad.yaml:5:5: bodies[0].mass: duplicate key (first given at line 4)");
}

TEST(YamlLoaderErrors, StringWhereANumberIsExpected) {
  EXPECT_EQ(error_of(with_line(4, "    mass: heavy")),
            "bad.yaml:4:11: bodies[0].mass: expected a number, got 'heavy'");
  EXPECT_EQ(error_of(with_line(4, "    mass: \"1.0\"")),
            "bad.yaml:4:11: bodies[0].mass: expected a number, got the string \"1.0\"");
  EXPECT_EQ(error_of(with_line(4, "    mass: [1.0]")),
            "bad.yaml:4:11: bodies[0].mass: expected a number, got a list of 1");
  EXPECT_EQ(error_of(with_line(5, "    position: [1.0, zero, free]")),
            "bad.yaml:5:21: bodies[0].position[1]: expected a number or 'free', got 'zero'");
}

TEST(YamlLoaderErrors, MissingRequiredField) {
  EXPECT_EQ(error_of(with_line(4, "")), "bad.yaml:2:5: bodies[0].mass: required field is missing");
  EXPECT_EQ(error_of(with_line(4, "    mas: 1.0")),
            "bad.yaml:4:5: bodies[0].mass: required field is missing (is 'mas' a misspelling "
            "of it?)");
  EXPECT_EQ(error_of(with_line(1, "bodys:")),
            "bad.yaml:1:1: bodies: required field is missing (is 'bodys' a misspelling of it?)");
  EXPECT_THAT(error_of(with_line(5, "")), HasSubstr("bodies[0].position: required field"));
  EXPECT_THAT(error_of(with_line(2, "  - kind: thing")),
              HasSubstr("bad.yaml:2:5: bodies[0].name: required field is missing"));
}

TEST(YamlLoaderErrors, MassMustBePositive) {
  EXPECT_EQ(error_of(with_line(4, "    mass: -1")),
            "bad.yaml:4:11: bodies[0].mass: must be positive, got '-1'");
  EXPECT_EQ(error_of(with_line(4, "    mass: 0")),
            "bad.yaml:4:11: bodies[0].mass: must be positive, got '0'");
  EXPECT_EQ(error_of(with_line(4, "    mass:")),
            "bad.yaml:4:5: bodies[0].mass: expected a number, got nothing");
}

TEST(YamlLoaderErrors, NonFiniteNumbers) {
  EXPECT_EQ(error_of(with_line(4, "    mass: .nan")),
            "bad.yaml:4:11: bodies[0].mass: must be a finite number, got '.nan'");
  EXPECT_EQ(error_of(with_line(14, "    acceleration: [0, 0, -.inf]")),
            "bad.yaml:14:26: effects[0].acceleration[2]: must be a finite number, got '-.inf'");
  EXPECT_THAT(error_of(with_line(11, "    surface: {type: paraboloid, a: .inf}")),
              StartsWith("bad.yaml:11:36: joints[0].surface.a: must be a finite number"));
}

TEST(YamlLoaderErrors, ThreeVectorsNeedThreeEntries) {
  EXPECT_EQ(error_of(with_line(14, "    acceleration: [0, -9.8]")),
            "bad.yaml:14:19: effects[0].acceleration: expected a list of 3 numbers [x, y, z], got "
            "a list of 2");
  EXPECT_THAT(error_of(with_line(5, "    position: [1.0, 0.0]")),
              StartsWith("bad.yaml:5:15: bodies[0].position: expected a list of 3 entries"));
  EXPECT_THAT(error_of(with_line(14, "    acceleration: 9.8")),
              StartsWith("bad.yaml:14:19: effects[0].acceleration: expected a list of 3"));
}

TEST(YamlLoaderErrors, JointNamesAnUnknownBody) {
  EXPECT_EQ(error_of(with_line(10, "    body: bal")),
            "bad.yaml:10:11: joints[0].body: unknown body 'bal'; did you mean 'ball'? (known "
            "bodies: 'ball')");
  EXPECT_EQ(error_of(with_line(14, "    acceleration: [0, 0, -9.8]\n    bodies: [ball, moon]")),
            "bad.yaml:15:20: effects[0].bodies[1]: unknown body 'moon' (known bodies: 'ball')");
}

TEST(YamlLoaderErrors, BodyListedTwiceForAnEffect) {
  EXPECT_EQ(error_of(with_line(14, "    acceleration: [0, 0, -9.8]\n    bodies: [ball, ball]")),
            "bad.yaml:15:20: effects[0].bodies[1]: body 'ball' is listed twice");
}

TEST(YamlLoaderErrors, DuplicateNames) {
  EXPECT_EQ(error_of(with_line(6,
                               "    velocity: [0.0, 0.2, free]\n"
                               "  - name: ball\n"
                               "    type: particle\n"
                               "    mass: 2.0\n"
                               "    position: [0, 0, 0]")),
            "bad.yaml:7:11: bodies[1].name: duplicate name 'ball' (already used by bodies[0] at "
            "line 2)");
  // Names are unique across bodies, joints and effects.
  EXPECT_THAT(error_of(with_line(8, "  - name: ball")),
              StartsWith("bad.yaml:8:11: joints[0].name: duplicate name 'ball'"));
  // Two unnamed effects of one type share the default name.
  EXPECT_THAT(error_of(with_appended("  - type: gravity\n    acceleration: [0, 0, -1]\n")),
              AllOf(StartsWith("bad.yaml:15:11: effects[1].type: duplicate name 'gravity' "
                               "(already used by effects[0] at line 13)"),
                    HasSubstr("give it a name")));
}

TEST(YamlLoaderErrors, NamesCannotHoldSeparators) {
  EXPECT_THAT(error_of(with_line(2, "  - name: my ball")),
              StartsWith("bad.yaml:2:11: bodies[0].name: 'my ball' cannot be a name"));
}

TEST(YamlLoaderErrors, UnknownTypes) {
  EXPECT_THAT(error_of(with_line(3, "    type: blob")),
              StartsWith("bad.yaml:3:11: bodies[0].type: unknown body type 'blob' (known body "
                         "types: 'particle'"));
  EXPECT_THAT(error_of(with_line(9, "    type: point_on_surfce")),
              StartsWith("bad.yaml:9:11: joints[0].type: unknown joint type 'point_on_surfce'; "
                         "did you mean 'point_on_surface'? (known joint types: "));
  EXPECT_THAT(
      error_of(with_line(11, "    surface: {type: hyperboloid, a: 0.5}")),
      StartsWith("bad.yaml:11:21: joints[0].surface.type: unknown surface type 'hyperboloid'"));
  EXPECT_THAT(error_of(with_line(13, "  - type: magnet")),
              StartsWith("bad.yaml:13:11: effects[0].type: unknown effect type 'magnet'"));
}

TEST(YamlLoaderErrors, EmptyOrWronglyShapedLists) {
  EXPECT_EQ(error_of("bodies: []\n"), "bad.yaml:1:9: bodies: must not be empty");
  EXPECT_THAT(error_of("bodies:\n  name: ball\n"),
              StartsWith("bad.yaml:2:3: bodies: expected a list, got a map"));
  EXPECT_EQ(error_of("bodies:\n  - ball\n"),
            "bad.yaml:2:5: bodies[0]: expected a map (key: value entries), got 'ball'");
}

TEST(YamlLoaderErrors, FreeValueNotDeterminedByAnyConstraint) {
  // Lines 1-6 and 12-14 of kBase under an empty `joints:` (which reads as
  // an empty list): nothing fixes z.
  std::string text;
  std::istringstream in(kBase);
  std::string line;
  for (int i = 1; std::getline(in, line); ++i) {
    if (i == 7) text.append("joints:\n");
    if (i < 7 || i > 11) text.append(line).append("\n");
  }
  EXPECT_EQ(error_of(text),
            "bad.yaml:5:26: bodies[0].position[2]: 'free' position of ball.z is not determined by "
            "the constraints; give a number");
  EXPECT_THAT(error_of(with_line(6, "    velocity: [free, 0.2, free]")),
              StartsWith("bad.yaml:6:27: bodies[0].velocity[2]: 'free' velocity of ball.z is not "
                         "determined by the constraints together with the 'free' ball.x; give a "
                         "number for one of them"));
}

TEST(YamlLoaderErrors, ParticleHasOnlyItsOwnPoint) {
  EXPECT_THAT(error_of(with_line(10, "    body: ball\n    point: [0, 0, 0.1]")),
              StartsWith("bad.yaml:11:12: joints[0].point: body 'ball' is a particle"));
}

TEST(YamlLoaderErrors, StepAndDurationMustBePositive) {
  EXPECT_EQ(error_of(with_appended("simulation:\n  dt: 0\n")),
            "bad.yaml:16:7: simulation.dt: must be positive, got '0'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  dt: -1e-3\n")),
            "bad.yaml:16:7: simulation.dt: must be positive, got '-1e-3'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  duration: 0\n")),
            "bad.yaml:16:13: simulation.duration: must be positive, got '0'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  duration: -5\n")),
            "bad.yaml:16:13: simulation.duration: must be positive, got '-5'");
  EXPECT_THAT(error_of(with_appended("simulation:\n  dt: 2\n  duration: 1\n")),
              StartsWith("bad.yaml:16:7: simulation.dt: the step dt = 2 s is longer than"));
}

TEST(YamlLoaderErrors, UnknownSchemeAndOtherChoices) {
  EXPECT_EQ(error_of(with_appended("simulation:\n  scheme: endpont\n")),
            "bad.yaml:16:11: simulation.scheme: 'endpont' is not one of 'endpoint', 'midpoint', "
            "'implicit', 'cvode', 'ida'; did you mean 'endpoint'?");
  EXPECT_THAT(error_of(with_appended("simulation:\n  scheme: rk4\n")),
              StartsWith("bad.yaml:16:11: simulation.scheme: 'rk4' is not one of"));
  EXPECT_THAT(error_of(with_appended("simulation:\n  cvode_method: gear\n")),
              StartsWith("bad.yaml:16:17: simulation.cvode_method: 'gear' is not one of 'adams', "
                         "'bdf'"));
  EXPECT_THAT(error_of(with_appended("simulation:\n  ida_form: plain\n")),
              StartsWith("bad.yaml:16:13: simulation.ida_form: 'plain' is not one of 'index2', "
                         "'ggl'"));
  EXPECT_THAT(error_of(with_appended("simulation:\n  initial_conditions: fix\n")),
              StartsWith("bad.yaml:16:23: simulation.initial_conditions: 'fix' is not one of"));
}

TEST(YamlLoaderErrors, NewtonSettingsAreChecked) {
  EXPECT_EQ(error_of(with_appended("simulation:\n  newton: {max_iterations: 2.5}\n")),
            "bad.yaml:16:28: simulation.newton.max_iterations: must be a whole number, got '2.5'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  newton: {residual_tolerance: 0}\n")),
            "bad.yaml:16:32: simulation.newton.residual_tolerance: must be positive, got '0'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  newton: {polish: maybe}\n")),
            "bad.yaml:16:20: simulation.newton.polish: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of(with_appended("simulation:\n  rtol: -1\n")),
            "bad.yaml:16:9: simulation.rtol: must be positive, got '-1'");
}

}  // namespace
}  // namespace hamilton
