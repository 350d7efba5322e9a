// URDF import: the three real robot files load into the expected bodies and
// joints with all of their mass; merged bodies carry the parallel-axis
// inertia; joint positions place the links by forward kinematics; the
// imported double pendulum moves exactly like the one built in code; the
// arms conserve energy and keep their joints under gravity; and every kind
// of bad file is one located line naming the link or joint.

#include <console_bridge/console.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "effects/joint_damper.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/simulator.hpp"
#include "joints/fixed_joint.hpp"
#include "joints/joint_coordinates.hpp"
#include "joints/joint_limit.hpp"
#include "joints/revolute_joint.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/energy_balance.hpp"
#include "support/start_refusal.hpp"
#include "support/temp_directory.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// Unoptimised builds (the Debug + ASan job) step about 100 times slower
// (UR5: 30 ms a step against 0.4 ms): there the default suite simulates a
// fraction of the time, which still runs every code path.
#ifdef NDEBUG
constexpr double kTimeFactor = 1.0;
#else
constexpr double kTimeFactor = 0.1;
#endif

std::string urdf_file(const std::string& name) { return std::string(URDF_DIR) + "/" + name; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The sum of every <mass value="..."/> in the file, read without urdfdom.
double file_mass(const std::string& path) {
  const std::string text = read_text(path);
  const std::regex mass(R"re(<mass\s+value\s*=\s*"([^"]*)")re");
  double sum = 0.0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), mass); it != std::sregex_iterator();
       ++it)
    sum += std::stod((*it)[1].str());
  return sum;
}

double model_mass(const System& s) {
  double m = 0.0;
  for (const auto& b : s.bodies()) m += b->mass();
  return m;
}

// Collects what the loader logs while it lives.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(64)) {
    logger()->sinks().push_back(sink_);
  }
  ~LogCapture() { logger()->sinks().pop_back(); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  std::string text() const {
    std::string out;
    for (const std::string& line : sink_->last_formatted()) out.append(line);
    return out;
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
};

const RigidBody& rigid(const System& s, const std::string& name) {
  const Body* b = s.find_body(name);
  EXPECT_NE(b, nullptr) << "no body " << name;
  return dynamic_cast<const RigidBody&>(*b);
}

Vector body_q(const State& x, const Body& b) {
  return x.q.segment(b.offset(), b.coordinate_count());
}
Vector body_v(const State& x, const Body& b) {
  return x.v.segment(b.offset(), b.coordinate_count());
}

// ------------------------------------------------------------- the files

struct RobotCase {
  const char* file;
  int bodies, joints, coordinates, rows, merged;
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.file; }

class UrdfRobots : public ::testing::TestWithParam<RobotCase> {};

// Expected, from the files: the double pendulum's base_link has mass, so it
// is welded to the world (3 bodies: base_link, link1, link2; joints: the
// weld, joint1, joint2). UR5: 'world' is massless, so it is the world;
// base_link hangs from it by the fixed world_joint; 'base', 'ee_link' and
// 'tool0' are massless frames merged into base_link and wrist_3_link (7
// bodies; world_joint + 6 revolute). Panda: panda_link0 welded; link8
// (massless), panda_hand and panda_hand_tcp merged into panda_link7 (10
// bodies: link0..7 and two fingers; weld + 7 revolute + 2 prismatic, and
// the coupler of panda_finger_joint2's <mimic>).
// Rows: 6 director rows per body, 6 per fixed, 5 per revolute or prismatic,
// 1 per coupler.
INSTANTIATE_TEST_SUITE_P(
    Files, UrdfRobots,
    ::testing::Values(RobotCase{"double_pendulum.urdf", 3, 3, 36, 3 * 6 + 6 + 2 * 5, 0},
                      RobotCase{"ur5_robot.urdf", 7, 7, 84, 7 * 6 + 6 + 6 * 5, 3},
                      RobotCase{"panda.urdf", 10, 11, 120, 10 * 6 + 6 + 9 * 5 + 1, 3}),
    [](const auto& p) {
      std::string n = p.param.file;
      return n.substr(0, n.find('.'));
    });

TEST_P(UrdfRobots, LoadWithTheFilesMassIntoTheExpectedBodiesAndJoints) {
  const RobotCase& c = GetParam();
  const std::string path = urdf_file(c.file);
  LogCapture log;
  const Model m = load_model(path);  // through the extension dispatch
  const System& s = m.system;
  std::cout << "[ measured ] " << c.file << ": " << s.bodies().size() << " bodies, "
            << s.constraints().size() - s.internal_constraint_count() << " joints, "
            << s.coordinate_count() << " coordinates, " << s.constraint_count()
            << " constraint rows, mass " << model_mass(s) << " kg, energy scale "
            << m.simulation.energy_scale << " J\n";
  EXPECT_EQ(static_cast<int>(s.bodies().size()), c.bodies);
  EXPECT_EQ(static_cast<int>(s.constraints().size() - s.internal_constraint_count()), c.joints);
  EXPECT_EQ(s.coordinate_count(), c.coordinates);
  EXPECT_EQ(s.constraint_count(), c.rows);
  EXPECT_NEAR(model_mass(s), file_mass(path), 1e-12 * file_mass(path));
  EXPECT_EQ(m.source, path);
  EXPECT_EQ(s.potentials().size(), 1u);  // gravity
  // Forward kinematics put the frames together: nothing to project.
  EXPECT_FALSE(m.consistency.moved_given_values());
  EXPECT_LT(m.consistency.position_residual_before, 1e-14);
  if (c.merged > 0)
    EXPECT_THAT(log.text(), HasSubstr("merged " + std::to_string(c.merged) + " fixed joints"));
  else
    EXPECT_THAT(log.text(), Not(HasSubstr("merged")));
  // Limits are on by default: the Panda's are all enforced (7 arm joints
  // and the leading finger), the UR5's ranges of a turn or more cannot be
  // (said once), the double pendulum's 0 .. 0 give none.
  EXPECT_EQ(s.unilateral_constraints().size(), std::string(c.file) == "panda.urdf" ? 8u : 0u);
  if (std::string(c.file) == "ur5_robot.urdf")
    EXPECT_THAT(log.text(), HasSubstr("joint limits are not enforced on 'elbow_joint', "));
  else
    EXPECT_THAT(log.text(), Not(HasSubstr("joint limits")));
  EXPECT_THAT(log.text(), Not(HasSubstr("urdfdom:")));  // nothing of urdfdom's own
}

TEST(Urdf, MergeOffKeepsMassiveFixedLinksAsWeldedBodies) {
  UrdfOptions o;
  o.merge_fixed_joints = false;
  LogCapture log;
  const Model m = load_urdf_model(urdf_file("panda.urdf"), o);
  // panda_hand becomes a body on the fixed panda_hand_joint; the massless
  // link8 and hand_tcp are still merged (a body needs mass).
  EXPECT_EQ(m.system.bodies().size(), 11u);
  EXPECT_NE(m.system.find_body("panda_hand"), nullptr);
  EXPECT_NE(m.system.find_constraint("panda_hand_joint"), nullptr);
  EXPECT_THAT(log.text(), HasSubstr("merged 2 fixed joints of massless links"));
  EXPECT_NEAR(model_mass(m.system), file_mass(urdf_file("panda.urdf")), 1e-12);
}

TEST(Urdf, GravityIsAnOption) {
  UrdfOptions o;
  o.gravity = false;
  const Model m = load_urdf_model(urdf_file("ur5_robot.urdf"), o);
  EXPECT_TRUE(m.system.potentials().empty());
  EXPECT_EQ(m.simulation.energy_scale, 0.0);
}

// Planar and floating joints, and a joint named like a link (URDF keeps the
// two apart; a System does not).
const char* const kFreeBodies = R"(<robot name="free">
  <link name="world"/>
  <link name="puck">
    <inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="ball">
    <inertial><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="puck" type="planar">
    <parent link="world"/><child link="puck"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="drop" type="floating">
    <parent link="world"/><child link="ball"/><origin xyz="1 0 2" rpy="0 0.3 0"/>
  </joint>
</robot>
)";

TEST(Urdf, PlanarIsAPlanarJointAndFloatingIsAFreeBody) {
  LogCapture log;
  const Model m = load_urdf_model_from_string(kFreeBodies, "free.urdf");
  const System& s = m.system;
  ASSERT_EQ(s.bodies().size(), 2u);
  ASSERT_EQ(s.constraints().size() - s.internal_constraint_count(), 1u);  // no joint for 'drop'
  const Constraint* planar = s.find_constraint("puck_joint");
  ASSERT_NE(planar, nullptr);
  EXPECT_EQ(planar->type(), "planar");
  EXPECT_EQ(s.constraint_count(), 2 * 6 + 3);
  EXPECT_THAT(log.text(), HasSubstr("joint 'puck' is called 'puck_joint' in the model"));

  // Free fall is exact for the endpoint scheme (constant force); the puck,
  // pressed into its plane, stays where it is.
  const RigidBody& ball = rigid(s, "ball");
  std::unique_ptr<Scheme> scheme = make_scheme(s, SchemeSpec{});
  scheme->initialize(m.initial.state);
  const double h = 1e-3;
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(scheme->advance(h).ok());
  const State& end = scheme->state();
  const double t = end.t;
  const Vector3 c0 = ball.point_map(ball.centre_of_mass()) * body_q(m.initial.state, ball);
  const Vector3 c = ball.point_map(ball.centre_of_mass()) * body_q(end, ball);
  EXPECT_LT((c0 - Vector3(1, 0, 2)).norm(), 1e-15);
  EXPECT_NEAR(c.z(), 2.0 - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(c.x(), 1.0, 1e-13);
  const RigidBody& puck = rigid(s, "puck");
  EXPECT_LT((body_q(end, puck) - body_q(m.initial.state, puck)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(UrdfErrors, ARobotWithoutMassHasNothingToSimulate) {
  try {
    load_urdf_model_from_string("<robot name=\"r\"><link name=\"a\"/></robot>", "frames.urdf");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), StartsWith("frames.urdf: no link has mass"));
  }
}

// urdfdom's console output goes through console_bridge's process-wide
// handler: loads from several threads at once must neither mix nor print.
TEST(Urdf, ConcurrentLoadsAreIndependentAndQuiet) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  std::vector<std::thread> threads;
  std::vector<int> bodies(4, 0);
  for (std::size_t k = 0; k < bodies.size(); ++k)
    threads.emplace_back([&bodies, k] {
      for (int i = 0; i < 3; ++i)
        bodies[k] +=
            static_cast<int>(load_urdf_model(urdf_file(k % 2 ? "panda.urdf" : "ur5_robot.urdf"))
                                 .system.bodies()
                                 .size());
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  // Only the loader's own notices, whole lines through the logger.
  std::istringstream err(::testing::internal::GetCapturedStderr());
  const std::regex notice(R"(\[(info|warning)\] \S+\.urdf: .*)");
  for (std::string line; std::getline(err, line);) {
    EXPECT_TRUE(std::regex_match(line, notice)) << line;
    EXPECT_THAT(line, Not(HasSubstr("urdfdom")));
  }
  EXPECT_EQ(bodies, (std::vector<int>{21, 30, 21, 30}));
}

// A host that installed its own console_bridge handler keeps it, and the
// load's messages do not reach it.
class HostHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    lines.push_back(text);
  }
  std::vector<std::string> lines;
};

TEST(Urdf, TheHostsConsoleBridgeHandlerStaysInPlace) {
  static HostHandler host;  // console_bridge may keep pointing at it
  console_bridge::OutputHandler* const before = console_bridge::getOutputHandler();
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_DEBUG);  // urdfdom is chatty
  console_bridge::useOutputHandler(&host);
  LogCapture log;
  load_urdf_model(urdf_file("double_pendulum.urdf"));
  EXPECT_EQ(console_bridge::getOutputHandler(), &host);
  EXPECT_EQ(console_bridge::getLogLevel(), console_bridge::CONSOLE_BRIDGE_LOG_DEBUG);
  CONSOLE_BRIDGE_logWarn("after the load");
  console_bridge::useOutputHandler(before);
  console_bridge::setLogLevel(level);
  EXPECT_EQ(host.lines, std::vector<std::string>{"after the load"});
}

// ------------------------------------------------------ merged inertia

// One link's mass properties as a file gives them, and where the link sits
// in the merged body's frame.
struct LinkData {
  double m;
  Vector3 xyz, rpy;  // the <inertial> origin, link frame
  Matrix3 J_I;       // about the centre of mass, inertial-frame axes
  Vector3 p_BL = Vector3::Zero();
  Matrix3 R_BL = Matrix3::Identity();
};

Matrix3 tensor(double ixx, double ixy, double ixz, double iyy, double iyz, double izz) {
  Matrix3 J;
  J << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return J;
}

Matrix3 shift(double m, const Vector3& c) {
  return m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
}

// The combination computed another way than the loader: every link's tensor
// moved to the body frame ORIGIN and summed there, then moved back to the
// combined centre of mass, with rotations straight from rpy (the loader goes
// through urdfdom's quaternions and sums about the centre of mass).
void expect_merged(const RigidBody& body, const std::vector<LinkData>& links) {
  double M = 0.0;
  Vector3 moment = Vector3::Zero();
  Matrix3 J_origin = Matrix3::Zero();
  for (const LinkData& l : links) {
    const Matrix3 R = l.R_BL * rotation_from_rpy(l.rpy.x(), l.rpy.y(), l.rpy.z());
    const Vector3 c = l.p_BL + l.R_BL * l.xyz;
    J_origin += R * l.J_I * R.transpose() + shift(l.m, c);
    M += l.m;
    moment += l.m * c;
  }
  const Vector3 c = moment / M;
  const Matrix3 J = J_origin - shift(M, c);
  EXPECT_NEAR(body.mass(), M, 1e-15 * M);
  EXPECT_LT((body.centre_of_mass() - c).norm(), 1e-15);
  EXPECT_LT((body.inertia() - J).cwiseAbs().maxCoeff(), 1e-14 * J.norm())
      << "loader\n"
      << body.inertia() << "\nexpected\n"
      << J;
  EXPECT_GT(std::abs(J(0, 1)) + std::abs(J(0, 2)) + std::abs(J(1, 2)), 1e-4 * J.norm())
      << "the case should have off-diagonal terms";
}

const char* const kMergeCase = R"(<robot name="merge">
  <link name="world"/>
  <link name="a">
    <inertial>
      <origin xyz="0.1 0.2 -0.1" rpy="0.3 -0.2 0.5"/>
      <mass value="2.0"/>
      <inertia ixx="0.05" ixy="0.004" ixz="-0.003" iyy="0.04" iyz="0.002" izz="0.03"/>
    </inertial>
  </link>
  <link name="b">
    <inertial>
      <origin xyz="0.02 -0.01 0.05" rpy="-0.4 0.1 1.2"/>
      <mass value="0.7"/>
      <inertia ixx="0.002" ixy="-0.0003" ixz="0.0001" iyy="0.003" iyz="0.0002" izz="0.0025"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="hinge" type="continuous">
    <parent link="world"/><child link="a"/>
    <origin xyz="0 0 1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="weld" type="fixed">
    <parent link="a"/><child link="b"/>
    <origin xyz="0.4 -0.1 0.2" rpy="0.1 0.7 -0.4"/>
  </joint>
  <joint name="tip_frame" type="fixed">
    <parent link="b"/><child link="tip"/>
    <origin xyz="0 0 0.3"/>
  </joint>
</robot>
)";

TEST(Urdf, MergedBodyCarriesTheParallelAxisInertia) {
  const Model m = load_urdf_model_from_string(kMergeCase, "merge.urdf");
  ASSERT_EQ(m.system.bodies().size(), 1u);  // b and the massless tip are part of a
  EXPECT_NE(m.system.find_constraint("hinge"), nullptr);
  const LinkData a{
      2.0, {0.1, 0.2, -0.1}, {0.3, -0.2, 0.5}, tensor(0.05, 0.004, -0.003, 0.04, 0.002, 0.03)};
  LinkData b{0.7,
             {0.02, -0.01, 0.05},
             {-0.4, 0.1, 1.2},
             tensor(0.002, -0.0003, 0.0001, 0.003, 0.0002, 0.0025)};
  b.p_BL = {0.4, -0.1, 0.2};
  b.R_BL = rotation_from_rpy(0.1, 0.7, -0.4);
  expect_merged(rigid(m.system, "a"), {a, b});
}

// The real case: panda_link8 (massless, 0.107 m along z) and panda_hand
// (turned -pi/4 about z) are merged into panda_link7. Numbers from panda.urdf.
TEST(Urdf, PandaHandIsMergedIntoLink7WithTheParallelAxisInertia) {
  const Model m = load_urdf_model(urdf_file("panda.urdf"));
  const LinkData link7{0.735522,
                       {1.0517e-02, -4.252e-03, 6.1597e-02},
                       Vector3::Zero(),
                       tensor(0.012516, -0.000428, -0.001196, 0.010027, -0.000741, 0.004815)};
  LinkData hand{0.73, {-0.01, 0, 0.03}, Vector3::Zero(), tensor(0.001, 0, 0, 0.0025, 0, 0.0017)};
  hand.p_BL = {0, 0, 0.107};
  hand.R_BL = rotation_from_rpy(0, 0, -std::numbers::pi / 4);
  expect_merged(rigid(m.system, "panda_link7"), {link7, hand});
}

// ------------------------------------------------- joint-space initial state

const char* const kTwoLinks = R"(<robot name="arm2">
  <link name="base">
    <inertial><mass value="3"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.2"/><mass value="1"/>
      <inertia ixx="0.02" iyy="0.02" izz="0.005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0.1 0 0.5" rpy="0.2 0 0.3"/><axis xyz="0 1 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="upper"/><child link="slider"/>
    <origin xyz="0 0.05 0.4" rpy="0 0.5 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";

// The joint coordinates of joint `name` at state x.
std::pair<double, double> joint_value(const System& s, const State& x, const std::string& name) {
  const Constraint* c = s.find_constraint(name);
  EXPECT_NE(c, nullptr);
  const JointCoordinates* jc = joint_coordinates_of(*c);
  EXPECT_NE(jc, nullptr);
  Vector q(c->local_size()), v(c->local_size()), position(1), rate(1);
  gather(*c, x.q, q);
  gather(*c, x.v, v);
  jc->joint_coordinates(q, v, position, rate);
  return {position[0], rate[0]};
}

TEST(Urdf, JointPositionsAndRatesPlaceTheArm) {
  UrdfOptions o;
  const double q1 = 0.7, q2 = 0.15, qd1 = -1.2, qd2 = 0.3;
  o.joint_positions = {{"shoulder", q1}, {"slide", q2}};
  o.joint_velocities = {{"shoulder", qd1}, {"slide", qd2}};
  const Model m = load_urdf_model_from_string(kTwoLinks, "arm2.urdf", o);
  const System& s = m.system;
  const State& x = m.initial.state;

  // By hand: X_WC = X_WP X_PJ X_J(q), rotations from rpy and axis-angle.
  const Vector3 a1 = Vector3(0, 1, 1).normalized();
  const Matrix3 R1 = rotation_from_rpy(0.2, 0, 0.3) * Eigen::AngleAxisd(q1, a1).toRotationMatrix();
  const Vector3 p1(0.1, 0, 0.5);
  const Matrix3 R2 = R1 * rotation_from_rpy(0, 0.5, 0);
  const Vector3 p2 = p1 + R1 * Vector3(0, 0.05, 0.4) + R2 * Vector3::UnitX() * q2;
  const Vector3 w1 = R1 * a1 * qd1;
  const Vector3 v2 = w1.cross(p2 - p1) + R2 * Vector3::UnitX() * qd2;

  const RigidBody& upper = rigid(s, "upper");
  const RigidBody& slider = rigid(s, "slider");
  const Vector qu = body_q(x, upper), qs = body_q(x, slider);
  const Vector vu = body_v(x, upper), vs = body_v(x, slider);
  EXPECT_LT((RigidBody::orientation(qu) - R1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((upper.origin_position(qu) - p1).norm(), 1e-15);
  EXPECT_LT((RigidBody::orientation(qs) - R2).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((slider.origin_position(qs) - p2).norm(), 1e-15);
  EXPECT_LT((RigidBody::angular_velocity(qu, vu) - w1).norm(), 1e-14);
  EXPECT_LT(upper.origin_velocity(vu).norm(), 1e-15);
  EXPECT_LT((RigidBody::angular_velocity(qs, vs) - w1).norm(), 1e-14);
  EXPECT_LT((slider.origin_velocity(vs) - v2).norm(), 1e-14);

  // The joint coordinates read back are the URDF joint positions.
  const auto [angle, angle_rate] = joint_value(s, x, "shoulder");
  const auto [disp, disp_rate] = joint_value(s, x, "slide");
  EXPECT_NEAR(angle, q1, 1e-14);
  EXPECT_NEAR(angle_rate, qd1, 1e-14);
  EXPECT_NEAR(disp, q2, 1e-14);
  EXPECT_NEAR(disp_rate, qd2, 1e-14);
  EXPECT_FALSE(m.consistency.moved_given_values());
}

TEST(Urdf, JointOptionsMustNameMovingJoints) {
  UrdfOptions o;
  o.joint_positions = {{"sholder", 0.1}};
  try {
    load_urdf_model_from_string(kTwoLinks, "arm2.urdf", o);
    FAIL() << "unknown joint accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), StartsWith("arm2.urdf: joint_positions: no joint 'sholder'"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'shoulder'?"));
  }
  UrdfOptions fixed;
  fixed.joint_velocities = {{"ee_fixed_joint", 1.0}};
  try {
    load_urdf_model(urdf_file("ur5_robot.urdf"), fixed);
    FAIL() << "fixed joint accepted";
  } catch (const ModelFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint_velocities: joint 'ee_fixed_joint' is fixed"));
  }
}

// ----------------------------------------------- the double pendulum in code

struct CodeModel {
  System system;
  State initial;
};

// double_pendulum.urdf written out by hand: the file's numbers, the world
// weld of the massive base_link, hinges about x whose frames are turned by
// Ry(pi/2) (the loader builds its own frame around the axis), and the
// initial state from the joint angles directly.
CodeModel double_pendulum_in_code(double q1, double q2, double qd1, double qd2) {
  CodeModel c;
  System& s = c.system;
  auto& base = s.emplace_body<RigidBody>(
      "base_link", 0.10159, Vector3(0.0030299, 2.6279E-13, 0.02912),
      tensor(2.636E-05, -1.007E-16, -2.3835E-06, 1.8042E-05, -4.6617E-09, 1.8795E-05));
  auto& link1 = s.emplace_body<RigidBody>(
      "link1", 0.26703, Vector3(0.0086107, 2.1727E-06, 0.036012),
      tensor(0.00040827, 1.2675E-09, 1.8738E-05, 0.00038791, 3.5443E-08, 3.6421E-05));
  auto& link2 = s.emplace_body<RigidBody>(
      "link2", 0.33238, Vector3(-0.0050107, 1.9371E-10, 0.10088),
      tensor(0.0011753, -3.854E-13, -2.9304E-08, 0.0011666, -5.2365E-12, 1.4553E-05));
  const Vector3 o1(0.0060872, 0, 0.035), o2(0.023, 0, 0.1);
  const Matrix3 z_along_x = rotation_from_rpy(0, std::numbers::pi / 2, 0);
  s.add_constraint(
      std::make_unique<FixedJoint>("weld", nullptr, FramePlacement{}, &base, FramePlacement{}));
  s.add_constraint(std::make_unique<RevoluteJoint>("joint1", &base, FramePlacement{o1, z_along_x},
                                                   &link1,
                                                   FramePlacement{Vector3::Zero(), z_along_x}));
  s.add_constraint(std::make_unique<RevoluteJoint>("joint2", &link1, FramePlacement{o2, z_along_x},
                                                   &link2,
                                                   FramePlacement{Vector3::Zero(), z_along_x}));
  s.add_potential(std::make_unique<Gravity>(
      "gravity", std::vector<const Body*>{&base, &link1, &link2}, Vector3(0, 0, -9.81)));
  s.finalize();

  const Vector3 x = Vector3::UnitX();
  const Pose X0{};
  const Pose X1{o1, rotation_from_axis_angle(x, q1)};
  const Pose X2{o1 + X1.R_WB * o2, X1.R_WB * rotation_from_axis_angle(x, q2)};
  const Vector3 w1 = qd1 * x, w2 = (qd1 + qd2) * x;  // the hinges keep x
  InitialState init;
  init.state.q.resize(36);
  init.state.v.resize(36);
  init.state.q << base.coordinates(X0), link1.coordinates(X1), link2.coordinates(X2);
  init.state.v << base.rates(X0, Vector3::Zero(), Vector3::Zero()),
      link1.rates(X1, Vector3::Zero(), w1), link2.rates(X2, w1.cross(X2.p_WBo - X1.p_WBo), w2);
  make_consistent(s, init, InconsistentPolicy::Refuse);
  c.initial = init.state;
  return c;
}

class Recorder final : public Observer {
 public:
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    q.push_back(s.q);
  }
  std::vector<Vector> q;
};

RunSummary run_endpoint(const System& s, const State& s0, double dt, double T, double scale,
                        Observer* observer = nullptr, Scheme** scheme_out = nullptr,
                        std::unique_ptr<Scheme>* keep = nullptr) {
  SchemeSpec spec;
  spec.name = "endpoint";
  std::unique_ptr<Scheme> scheme = make_scheme(s, spec);
  RunOptions o;
  o.dt = dt;
  o.duration = T;
  o.energy_scale = scale;
  RunSummary r = simulate(s, *scheme, s0, o, observer);
  if (scheme_out) *scheme_out = scheme.get();
  if (keep) *keep = std::move(scheme);
  return r;
}

TEST(Urdf, DoublePendulumMatchesTheOneBuiltInCode) {
  const double q1 = 0.6, q2 = -0.4, qd1 = 0.5, qd2 = 0.0;
  UrdfOptions o;
  o.joint_positions = {{"joint1", q1}, {"joint2", q2}};
  o.joint_velocities = {{"joint1", qd1}};
  o.joint_damping = false;  // the twin has none
  const Model urdf = load_urdf_model(urdf_file("double_pendulum.urdf"), o);
  const CodeModel code = double_pendulum_in_code(q1, q2, qd1, qd2);
  ASSERT_EQ(urdf.system.coordinate_count(), code.system.coordinate_count());
  ASSERT_EQ(urdf.system.constraint_count(), code.system.constraint_count());
  EXPECT_LT((urdf.initial.state.q - code.initial.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((urdf.initial.state.v - code.initial.v).cwiseAbs().maxCoeff(), 1e-15);

  Recorder a, b;
  const double T = std::max(1.0 * kTimeFactor, 0.25);
  const RunSummary ra = run_endpoint(urdf.system, urdf.initial.state, 1e-3, T, 0.0, &a);
  const RunSummary rb = run_endpoint(code.system, code.initial, 1e-3, T, 0.0, &b);
  ASSERT_TRUE(ra.completed && rb.completed);
  ASSERT_EQ(a.q.size(), b.q.size());
  double diff = 0.0, swing = 0.0;
  for (std::size_t i = 0; i < a.q.size(); ++i) {
    diff = std::max(diff, (a.q[i] - b.q[i]).cwiseAbs().maxCoeff());
    swing = std::max(swing, (a.q[i] - a.q.front()).cwiseAbs().maxCoeff());
  }
  std::cout << "[ measured ] double pendulum, URDF vs code over " << T
            << " s: max |q_urdf - q_code| = " << diff << " (motion " << swing << ")\n";
  EXPECT_LT(diff, 1e-12);
  EXPECT_GT(swing, 0.05);  // it does swing
}

// -------------------------------------------------- the arms under gravity

struct ArmRun {
  RunSummary summary;
  double moved = 0.0;  // largest change of a joint coordinate, rad or m
};

// The Panda starts in its "ready" pose, inside its limits (its zero pose is
// outside joint 4's); the UR5 in its zero pose (the arm stretched
// horizontally), both at rest. Conservative: no dampers, and no stops (a
// dead stop takes energy; the Panda with them is tests/test_contacts.cpp).
UrdfOptions arm_options(const std::string& file) {
  UrdfOptions o;
  o.joint_damping = false;  // gravity only
  o.joint_limits = false;
  if (file == "panda.urdf")
    o.joint_positions = {{"panda_joint2", -0.785},
                         {"panda_joint4", -2.356},
                         {"panda_joint6", 1.571},
                         {"panda_joint7", 0.785}};
  return o;
}

ArmRun run_arm(const std::string& file, double T) {
  const Model m = load_urdf_model(urdf_file(file), arm_options(file));
  std::unique_ptr<Scheme> scheme;
  ArmRun r;
  r.summary = run_endpoint(m.system, m.initial.state, 1e-3, T, m.simulation.energy_scale, nullptr,
                           nullptr, &scheme);
  const State& end = scheme->state();
  for (const auto& c : m.system.constraints()) {
    const JointCoordinates* jc = joint_coordinates_of(*c);
    if (!jc || jc->joint_coordinate_count() != 1) continue;
    r.moved = std::max(r.moved, std::abs(joint_value(m.system, end, c->name()).first -
                                         joint_value(m.system, m.initial.state, c->name()).first));
  }
  const auto* hs = dynamic_cast<const HamiltonScheme*>(scheme.get());
  const int unknowns = hs ? hs->unknown_count() : 0;
  std::cout << "[ measured ] " << file << ", " << T << " s at dt = 1e-3 (endpoint, " << unknowns
            << " unknowns): max |dE| / E_s = " << r.summary.energy.max_abs
            << " (E_s = " << r.summary.energy_scale
            << " J = sum m g reach), max |g| = " << r.summary.position.max_abs
            << ", velocity constraint " << r.summary.velocity.max_abs << ", Newton "
            << double(r.summary.newton_iterations_total) / double(r.summary.steps)
            << " solves/step, " << 1e6 * r.summary.seconds_per_step() << " us/step, run "
            << r.summary.wall_seconds << " s; largest joint motion " << r.moved << "\n";
  return r;
}

void expect_conservative(const ArmRun& r, double T) {
  const long steps = std::lround(T / 1e-3);
  ASSERT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  EXPECT_FALSE(r.summary.failure.has_value());
  EXPECT_EQ(r.summary.steps, steps);
  EXPECT_LT(r.summary.energy.max_abs, 1e-10);
  EXPECT_LT(r.summary.position.max_abs, 1e-12);
  EXPECT_GT(r.moved, 1e-3);  // the arm falls: the test is not of a robot at rest
}

TEST(UrdfArms, Ur5OneSecond) {
  const double T = 1.0 * kTimeFactor;
  expect_conservative(run_arm("ur5_robot.urdf", T), T);
}
TEST(UrdfArms, PandaOneSecond) {
  const double T = 1.0 * kTimeFactor;
  expect_conservative(run_arm("panda.urdf", T), T);
}
// CTest label `long` (tests/CMakeLists_urdf.cmake): 10 s whatever the build.
TEST(UrdfLong, Ur5TenSeconds) { expect_conservative(run_arm("ur5_robot.urdf", 10.0), 10.0); }
TEST(UrdfLong, PandaTenSeconds) { expect_conservative(run_arm("panda.urdf", 10.0), 10.0); }

// ------------------------------------------------------------ bad input

const char* const kLinkA =
    R"(<link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
const char* const kLinkB =
    R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
const char* const kLinkC =
    R"(<link name="c"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
  std::ostringstream s;
  s << "<joint name=\"" << name << "\" type=\"" << type << "\"><parent link=\"" << parent
    << "\"/><child link=\"" << child << "\"/><axis xyz=\"0 0 1\"/>"
    << "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  return s.str();
}

// A robot of the given lines, one element per line (line 1 is <robot>).
std::string robot(const std::vector<std::string>& lines) {
  std::string out = "<robot name=\"bad\">\n";
  for (const std::string& l : lines) out.append(l).append("\n");
  return out.append("</robot>\n");
}

// Loads `text` from a file in a scratch directory; the error must be one
// line starting with the file's path. Nothing may reach stdout or stderr.
std::string error_of(const std::string& text, const std::string& name = "bad.urdf") {
  const testing::TempDirectory dir("urdf");
  const std::string path = dir.write(name, text);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    load_model(path);
    message = "(loaded)";
  } catch (const ModelFileError& e) {
    message = e.what();
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_THAT(message, StartsWith(path + ":"));
  // Shown without the scratch directory, for the test's own assertions.
  return "bad.urdf" + message.substr(path.size());
}

TEST(UrdfErrors, MalformedXmlIsAtTheParsersLine) {
  const std::string msg = error_of("<robot name=\"r\">\n<link name=\"a\"\n");
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:2:"));
  EXPECT_THAT(msg, HasSubstr("XML syntax error"));
}

TEST(UrdfErrors, MissingFileSaysSo) {
  try {
    load_model("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/robot.urdf: cannot read model file (No such file or directory)");
  }
}

TEST(UrdfErrors, TwoRootsNameTheSecond) {
  const std::string msg = error_of(robot({kLinkA, kLinkB}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:3:1: link 'b': a second root link"));
  EXPECT_THAT(msg, HasSubstr("'a' at line 2"));
}

// A link with two parent joints (urdfdom keeps one silently), a loop off to
// the side of a tree whose root urdfdom finds, and a robot that is all loop.
TEST(UrdfErrors, LoopsNameTheirJoints) {
  const std::string two_parents =
      error_of(robot({kLinkA, kLinkB, kLinkC, joint("j1", "fixed", "a", "b"),
                      joint("j2", "fixed", "b", "c"), joint("j3", "fixed", "c", "b")}));
  std::cout << "[ message ] " << two_parents << "\n";
  EXPECT_THAT(two_parents, StartsWith("bad.urdf:7:1: joint 'j3': link 'b' is already the child of "
                                      "joint 'j1' (line 5)"));
  const std::string side_loop = error_of(robot(
      {kLinkA, kLinkB, kLinkC, joint("j2", "fixed", "b", "c"), joint("j3", "fixed", "c", "b")}));
  std::cout << "[ message ] " << side_loop << "\n";
  EXPECT_THAT(side_loop, StartsWith("bad.urdf:5:1: joint 'j2': joints "));
  EXPECT_THAT(side_loop, HasSubstr("form a closed loop through links"));
  EXPECT_THAT(side_loop, HasSubstr("'j3'"));
  const std::string all_loop = error_of(robot(
      {kLinkA, kLinkB, joint("j1", "revolute", "a", "b"), joint("j2", "revolute", "b", "a")}));
  std::cout << "[ message ] " << all_loop << "\n";
  EXPECT_THAT(all_loop, StartsWith("bad.urdf:4:1: joint 'j1': joints "));
  EXPECT_THAT(all_loop, HasSubstr("so the robot has no root link"));
}

TEST(UrdfErrors, NegativeMassNamesTheLink) {
  const std::string msg = error_of(robot(
      {kLinkA,
       R"(<link name="b"><inertial><mass value="-2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>)",
       joint("j1", "revolute", "a", "b")}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:3:1: link 'b': mass must be zero"));
  EXPECT_THAT(msg, HasSubstr("got -2 kg"));
}

TEST(UrdfErrors, MasslessLinkOnAMovingJointNamesLinkAndJoint) {
  const std::string msg = error_of(
      robot({kLinkA, R"(<link name="frame"/>)", joint("spin", "continuous", "a", "frame")}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:3:1: link 'frame': has no mass"));
  EXPECT_THAT(msg, HasSubstr("continuous joint 'spin'"));
  EXPECT_THAT(msg, HasSubstr("attach it by a fixed joint"));
}

TEST(UrdfErrors, UnknownJointTypeNamesTheJoint) {
  const std::string msg = error_of(robot({kLinkA, kLinkB, joint("j1", "revolut", "a", "b")}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:4:1: joint 'j1': unknown joint type 'revolut'; did you "
                              "mean 'revolute'?"));
}

TEST(UrdfErrors, NonPhysicalInertiaIsRefusedWithTheFileAndLink) {
  const std::string msg = error_of(robot(
      {kLinkA,
       R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.5" ixy="0" ixz="0" iyz="0"/></inertial></link>)",
       joint("j1", "revolute", "a", "b")}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:3:1: link 'b': body 'b': inertia violates the triangle"));
}

// 5 significant digits cannot show that a flat body has J1 + J2 >= J3.
TEST(Urdf, TriangleRoundOffIsRepairedWithAWarning) {
  LogCapture log;
  const Model m = load_urdf_model_from_string(
      robot(
          {kLinkA,
           R"(<link name="plate"><inertial><mass value="1"/><inertia ixx="0.5" iyy="0.5" izz="1.000002" ixy="0" ixz="0" iyz="0"/></inertial></link>)",
           joint("j1", "revolute", "a", "plate")}),
      "plate.urdf");
  const Matrix3& J = rigid(m.system, "plate").inertia();
  // The gap is 1e-5 of the file's trace, 0.5 + 0.5 + 1.000002 kg m^2.
  EXPECT_NEAR(J(0, 0) + J(1, 1) - J(2, 2), 1e-5 * 2.000002, 1e-15);
  EXPECT_EQ(J(2, 2), 1.000002);
  EXPECT_THAT(log.text(), HasSubstr("plate.urdf: link 'plate': principal moments"));
  EXPECT_THAT(log.text(), HasSubstr("within the round-off of the file's digits"));
}

// urdfdom's own refusals (here: a revolute joint without <limit>) are
// passed through, one line, with the file name; none of its console output
// reaches the terminal.
TEST(UrdfErrors, UrdfdomMessagesArePassedThroughOnOneLine) {
  const std::string msg = error_of(
      robot({kLinkA, kLinkB,
             R"(<joint name="j1" type="revolute"><parent link="a"/><child link="b"/></joint>)"}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf: urdfdom cannot read the robot: "));
  EXPECT_THAT(msg, HasSubstr("Joint [j1] is of type REVOLUTE but it does not specify limits"));
}

TEST(UrdfErrors, ZeroAxisNamesTheJoint) {
  const std::string msg = error_of(robot(
      {kLinkA, kLinkB,
       R"(<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>)"}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:4:1: joint 'j1': the axis of a continuous joint"));
}

// ------------------------------------------- YAML models that include a URDF

std::string models_file(const std::string& name) { return std::string(URDF_DIR) + "/../" + name; }

struct Trajectory {
  RunSummary summary;
  std::vector<Vector> q;
};

Trajectory run_model(const Model& m, double T) {
  Recorder rec;
  Trajectory t;
  t.summary = run_endpoint(m.system, m.initial.state, 1e-3, T, m.simulation.energy_scale, &rec);
  t.q = std::move(rec.q);
  return t;
}

double max_difference(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return d;
}

// The four-bar's tree from a URDF, its loop closed by a YAML joint: the
// closed loop holds to round-off, and the motion is the one of the model
// written wholly in YAML (models/S4_fourbar.yaml: same bodies, frames and
// start, in the same order).
TEST(UrdfInclude, FourBarClosedInYamlKeepsItsLoopAndMatchesTheYamlFourBar) {
  const Model m = load_model(models_file("S4_fourbar_urdf.yaml"));
  EXPECT_EQ(m.system.bodies().size(), 3u);
  EXPECT_EQ(m.system.constraint_count(), 35);  // 3 x 6 directors, 3 x 5 hinges, 2 closure
  EXPECT_LT(m.consistency.position_moved, 1e-12);
  EXPECT_LT(m.consistency.velocity_moved, 1e-12);
  const double T = std::max(2.0 * kTimeFactor, 0.5);
  const Trajectory a = run_model(m, T);
  ASSERT_TRUE(a.summary.completed);
  std::cout << "[ measured ] S4 four-bar, URDF tree + YAML loop closure, " << T
            << " s at dt = 1e-3: max |g| = " << a.summary.position.max_abs
            << ", max |dE| / E_s = " << a.summary.energy.max_abs << "\n";
  EXPECT_LT(a.summary.position.max_abs, 1e-12);
  EXPECT_LT(a.summary.energy.max_abs, 1e-10);

  const Model yaml = load_model(models_file("S4_fourbar.yaml"));
  ASSERT_EQ(yaml.system.coordinate_count(), m.system.coordinate_count());
  const Trajectory b = run_model(yaml, T);
  const double diff = max_difference(a.q, b.q);
  std::cout << "[ measured ] the same against models/S4_fourbar.yaml: max |q_urdf - q_yaml| = "
            << diff << "\n";
  EXPECT_LT(diff, 1e-12);
}

TEST(UrdfInclude, Ur5WithAdditionsKeepsItsWristOnTheTable) {
  const Model m = load_model(models_file("ur5_with_additions.yaml"));
  EXPECT_EQ(m.system.bodies().size(), 7u);
  EXPECT_EQ(m.system.constraint_count(), 79);   // 78 of the robot + the table's one row
  EXPECT_EQ(m.system.potentials().size(), 2u);  // gravity and the tether
  const Trajectory t = run_model(m, std::max(1.0 * kTimeFactor, 0.2));
  ASSERT_TRUE(t.summary.completed);
  EXPECT_LT(t.summary.position.max_abs, 1e-12);
  EXPECT_LT(t.summary.energy.max_abs, 1e-10);
  // The wrist's origin (its centre of mass: the merged links are massless)
  // stays at the table's height while it moves across it.
  const Body& wrist = *m.system.find_body("wrist_3_link");
  const double z0 = 0.23787626676802609;
  double height = 0.0, travel = 0.0;
  for (const Vector& q : t.q) {
    height = std::max(height, std::abs(q[wrist.offset() + 2] - z0));
    travel = std::max(
        travel, (q.segment(wrist.offset(), 2) - t.q.front().segment(wrist.offset(), 2)).norm());
  }
  EXPECT_LT(height, 1e-12);
  EXPECT_GT(travel, 0.01);
}

TEST(UrdfInclude, GravityOffLeavesTheRobotAtRest) {
  const std::string yaml =
      "include:\n  urdf: urdf/ur5_robot.urdf\n  gravity: false\n"
      "simulation: {duration: 0.1}\n";
  const Model m = load_yaml_model_from_string(yaml, models_file("inline.yaml"));
  EXPECT_TRUE(m.system.potentials().empty());
  const Trajectory t = run_model(m, 0.1);
  ASSERT_TRUE(t.summary.completed);
  EXPECT_LT(max_difference({t.q.back()}, {t.q.front()}), 1e-14);
}

TEST(UrdfInclude, JointValuesComeFromTheYaml) {
  const std::string yaml =
      "include:\n  urdf: urdf/double_pendulum.urdf\n"
      "  joint_positions: {joint1: 0.6, joint2: -0.4}\n"
      "  joint_velocities: {joint1: 0.5}\n";
  const Model m = load_yaml_model_from_string(yaml, models_file("inline.yaml"));
  const CodeModel code = double_pendulum_in_code(0.6, -0.4, 0.5, 0.0);
  EXPECT_LT((m.initial.state.q - code.initial.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((m.initial.state.v - code.initial.v).cwiseAbs().maxCoeff(), 1e-15);
}

// The URDF's joint names are joints of the model: YAML elements on joint
// coordinates (a joint spring, a coupler) can name them.
TEST(UrdfInclude, YamlElementsNameTheUrdfsJoints) {
  const std::string yaml =
      "include:\n  urdf: urdf/double_pendulum.urdf\n  joint_damping: false\n"
      "  joint_positions: {joint1: 0.3, joint2: 0.6}\n"
      "joints:\n  - {name: gear, type: coupler, follower: joint2, leader: joint1, ratio: 2.0, "
      "offset: 0.0}\n"
      "effects:\n  - {name: twist, type: joint_spring, joint: joint1, stiffness: 0.5, "
      "rest_position: 0.0}\n";
  const Model m = load_yaml_model_from_string(yaml, models_file("inline.yaml"));
  EXPECT_EQ(m.system.potentials().size(), 2u);       // gravity and the spring
  EXPECT_FALSE(m.consistency.moved_given_values());  // 0.6 = 2 x 0.3: on the coupler
  const Trajectory t = run_model(m, 0.2);
  ASSERT_TRUE(t.summary.completed);
  EXPECT_LT(t.summary.energy.max_abs, 1e-10);
  EXPECT_LT(t.summary.position.max_abs, 1e-12);
  // The coupler holds: joint2 = 2 joint1 along the way.
  State end;
  end.q = t.q.back();
  end.v = Vector::Zero(end.q.size());
  const double q1 = joint_value(m.system, end, "joint1").first;
  const double q2 = joint_value(m.system, end, "joint2").first;
  EXPECT_NEAR(q2, 2.0 * q1, 1e-12);
  EXPECT_GT(std::abs(q1 - 0.3), 1e-3);  // it moved
}

// Loads a YAML model that includes `urdf`, both written to a scratch
// directory; the message, one line, with the directory shown as "DIR".
std::string include_error_of(const std::string& yaml, const std::string& urdf = "") {
  const testing::TempDirectory dir("urdf");
  const std::string path = dir.write("model.yaml", yaml);
  if (!urdf.empty()) dir.write("robot.urdf", urdf);
  std::string message = "(loaded)";
  try {
    load_model(path);
  } catch (const ModelFileError& e) {
    message = e.what();
  }
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  const std::string folder = std::filesystem::path(path).parent_path().string();
  for (std::size_t at; (at = message.find(folder)) != std::string::npos;)
    message.replace(at, folder.size(), "DIR");
  std::cout << "[ message ] " << message << "\n";
  return message;
}

const std::string kTwoLinkInclude = "include:\n  urdf: robot.urdf\n";

TEST(UrdfIncludeErrors, AreInTheYamlOrInTheUrdfWhereTheyAre) {
  const std::string arm = kTwoLinks;
  // The include's own fields.
  EXPECT_THAT(include_error_of("include:\n  urdf: nothere.urdf\n"),
              StartsWith("DIR/model.yaml:2:9: include.urdf: no URDF file 'DIR/nothere.urdf'"));
  EXPECT_THAT(include_error_of(kTwoLinkInclude + "  gravty: false\n", arm),
              StartsWith("DIR/model.yaml:3:3: include.gravty: unknown key; did you mean "
                         "'gravity'?"));
  EXPECT_THAT(include_error_of(kTwoLinkInclude + "  joint_positions: {shoulde: 1}\n", arm),
              AllOf(StartsWith("DIR/model.yaml:3:30: include.joint_positions.shoulde: no joint "
                               "'shoulde' in the robot; did you mean 'shoulder'?")));
  EXPECT_THAT(include_error_of(kTwoLinkInclude + "  joint_velocities: {shoulder: .nan}\n", arm),
              StartsWith("DIR/model.yaml:3:32: include.joint_velocities.shoulder:"));
  // The URDF's errors at the URDF's lines.
  EXPECT_THAT(include_error_of(kTwoLinkInclude, "<robot name=\"r\">\n<link name=\"a\"\n"),
              StartsWith("DIR/robot.urdf:2:"));
  // Additions that name the robot's links.
  EXPECT_THAT(
      include_error_of(
          kTwoLinkInclude + "joints:\n  - {name: j, type: spherical, bodies: [world, uper]}\n",
          arm),
      StartsWith("DIR/model.yaml:4:48: joints[0].bodies[1]: unknown body 'uper'; did you mean "
                 "'upper'?"));
  EXPECT_THAT(
      include_error_of(kTwoLinkInclude +
                           "bodies:\n  - {name: upper, type: particle, mass: 1, position: "
                           "[0, 0, 0]}\n",
                       arm),
      StartsWith("DIR/model.yaml:4:12: bodies[0].name: duplicate name 'upper' (already used by "
                 "the included robot DIR/robot.urdf)"));
  // A link that a fixed joint merged into its parent is not a body.
  EXPECT_THAT(
      include_error_of("include:\n  urdf: " + urdf_file("ur5_robot.urdf") +
                       "\neffects:\n  - {type: spring, bodies: [world, ee_link], stiffness: 1, "
                       "rest_length: 0}\n"),
      AllOf(StartsWith("DIR/model.yaml:4:36: effects[0].bodies[1]: link 'ee_link' of "),
            HasSubstr("merged it into body 'wrist_3_link'")));
}

// ---------------------------------------- one model, in URDF and in YAML

// A spatial chain hanging from the world: three links with off-diagonal
// inertia tensors in rotated inertial frames, joints whose frames are turned
// by an rpy (j1, j3) or by a tilted axis (j2), a prismatic joint among them.
// The YAML twin is written from the same numbers by this test's own
// kinematics: world poses composed from the joint origins, tensors turned
// into the link axes.
struct ChainLink {
  std::string name;
  double mass;
  Vector3 com, com_rpy;
  double ixx, ixy, ixz, iyy, iyz, izz;
};
struct ChainJoint {
  std::string name, type, parent, child;
  Vector3 xyz, rpy, axis;
};

const std::vector<ChainLink> kChainLinks = {
    {"l1", 1.2, {0.2, 0.01, -0.02}, {0.1, 0.2, -0.3}, 0.02, 0.003, -0.002, 0.03, 0.001, 0.025},
    {"l2", 0.8, {0.15, -0.02, 0.03}, {-0.2, 0.1, 0.4}, 0.01, -0.001, 0.0015, 0.012, -0.002, 0.008},
    {"l3", 0.5, {0.05, 0.04, 0.1}, {0.3, -0.1, 0.2}, 0.004, 0.0005, -0.0003, 0.005, 0.0004, 0.003}};
const std::vector<ChainJoint> kChainJoints = {
    {"j1", "continuous", "world", "l1", {0.1, -0.05, 0.2}, {0.3, -0.2, 0.5}, {0, 0, 1}},
    {"j2", "continuous", "l1", "l2", {0.4, 0.1, -0.05}, {0, 0, 0}, {0.2, 0.9, -0.3}},
    {"j3", "prismatic", "l2", "l3", {0.35, -0.1, 0.08}, {-0.4, 0.25, 0.1}, {0, 0, 1}}};

// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Matrix3 urdf_rpy(const Vector3& a) {
  return (Eigen::AngleAxisd(a[2], Vector3::UnitZ()) * Eigen::AngleAxisd(a[1], Vector3::UnitY()) *
          Eigen::AngleAxisd(a[0], Vector3::UnitX()))
      .toRotationMatrix();
}

std::string numbers(const Eigen::Ref<const Vector>& v, const char* sep = " ") {
  std::ostringstream s;
  s.precision(17);
  for (Index i = 0; i < v.size(); ++i) s << (i ? sep : "") << v[i];
  return s.str();
}

std::string chain_urdf() {
  std::ostringstream s;
  s << "<robot name=\"chain\">\n  <link name=\"world\"/>\n";
  for (const ChainLink& l : kChainLinks)
    s << "  <link name=\"" << l.name << "\"><inertial><origin xyz=\"" << numbers(l.com)
      << "\" rpy=\"" << numbers(l.com_rpy) << "\"/><mass value=\"" << l.mass
      << "\"/><inertia ixx=\"" << l.ixx << "\" ixy=\"" << l.ixy << "\" ixz=\"" << l.ixz
      << "\" iyy=\"" << l.iyy << "\" iyz=\"" << l.iyz << "\" izz=\"" << l.izz
      << "\"/></inertial></link>\n";
  for (const ChainJoint& j : kChainJoints)
    s << "  <joint name=\"" << j.name << "\" type=\"" << j.type << "\"><parent link=\"" << j.parent
      << "\"/><child link=\"" << j.child << "\"/><origin xyz=\"" << numbers(j.xyz) << "\" rpy=\""
      << numbers(j.rpy) << "\"/><axis xyz=\"" << numbers(j.axis)
      << "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  s << "</robot>\n";
  return s.str();
}

std::string matrix_yaml(const Matrix3& M) {
  std::ostringstream s;
  s << "[";
  for (Index i = 0; i < 3; ++i)
    s << (i ? ", " : "") << "[" << numbers(M.row(i).transpose(), ", ") << "]";
  return s.str() + "]";
}

std::string chain_yaml() {
  std::ostringstream s;
  s << "bodies:\n";
  std::map<std::string, std::pair<Matrix3, Vector3>> pose = {
      {"world", {Matrix3::Identity(), Vector3::Zero()}}};
  for (std::size_t i = 0; i < kChainLinks.size(); ++i) {
    const ChainLink& l = kChainLinks[i];
    const ChainJoint& j = kChainJoints[i];  // the joint above link i
    const auto& [R_P, p_P] = pose.at(j.parent);
    const Matrix3 R = R_P * urdf_rpy(j.rpy);  // joint positions 0: the child frame is the joint's
    const Vector3 p = p_P + R_P * j.xyz;
    pose[l.name] = {R, p};
    Matrix3 J_I;
    J_I << l.ixx, l.ixy, l.ixz, l.ixy, l.iyy, l.iyz, l.ixz, l.iyz, l.izz;
    const Matrix3 R_LI = urdf_rpy(l.com_rpy);
    s << "  - name: " << l.name << "\n    type: rigid_body\n    mass: " << l.mass
      << "\n    centre_of_mass: [" << numbers(l.com, ", ")
      << "]\n    inertia: " << matrix_yaml(R_LI * J_I * R_LI.transpose()) << "\n    position: ["
      << numbers(p, ", ") << "]\n    orientation: {matrix: " << matrix_yaml(R) << "}\n";
  }
  s << "joints:\n";
  for (const ChainJoint& j : kChainJoints) {
    s << "  - name: " << j.name << "\n    type: " << (j.type == "continuous" ? "revolute" : j.type)
      << "\n    bodies: [" << j.parent << ", " << j.child << "]\n";
    // The joint frame: the origin's rpy, or a frame around a tilted axis.
    if (j.axis == Vector3::UnitZ())
      s << "    frame_A: {position: [" << numbers(j.xyz, ", ")
        << "], orientation: {matrix: " << matrix_yaml(urdf_rpy(j.rpy)) << "}}\n";
    else
      s << "    frame_A: {position: [" << numbers(j.xyz, ", ") << "], axis: ["
        << numbers(j.axis, ", ") << "]}\n    frame_B: {axis: [" << numbers(j.axis, ", ") << "]}\n";
    // The URDF's <limit> of its prismatic joint (the continuous ones have none).
    if (j.type == "prismatic") s << "    limits: [-1, 1]\n";
  }
  s << "effects:\n  - type: gravity\n    acceleration: [0, 0, -9.81]\n";
  return s.str();
}

TEST(UrdfAndYaml, TheSameChainGivesTheSameTrajectory) {
  for (const ChainJoint& j : kChainJoints)  // each joint frame is turned one way only
    ASSERT_TRUE(j.rpy.isZero() || j.axis == Vector3::UnitZ());
  const Model urdf = load_urdf_model_from_string(chain_urdf(), "chain.urdf");
  const Model yaml = load_yaml_model_from_string(chain_yaml(), "chain.yaml");
  ASSERT_EQ(urdf.system.coordinate_count(), yaml.system.coordinate_count());
  ASSERT_EQ(urdf.system.constraint_count(), yaml.system.constraint_count());
  ASSERT_EQ(urdf.system.unilateral_row_count(), 2);  // the slider's stops, from both files
  ASSERT_EQ(yaml.system.unilateral_row_count(), 2);
  EXPECT_LT((urdf.initial.state.q - yaml.initial.state.q).cwiseAbs().maxCoeff(), 1e-15);
  const double T = 1.0;
  const Trajectory a = run_model(urdf, T), b = run_model(yaml, T);
  ASSERT_TRUE(a.summary.completed && b.summary.completed);
  double swing = 0.0;
  for (const Vector& q : a.q) swing = std::max(swing, (q - a.q.front()).cwiseAbs().maxCoeff());
  const double diff = max_difference(a.q, b.q);
  std::cout << "[ measured ] 3-link spatial chain, URDF vs YAML over " << T
            << " s at dt = 1e-3: max |q_urdf - q_yaml| = " << diff << " (motion " << swing << ")\n";
  EXPECT_LT(diff, 1e-12);
  EXPECT_GT(swing, 0.1);
}

// ------------------------------------------------ mimic, damping, friction

// The Panda's file: panda_finger_joint2 mimics panda_finger_joint1 (ratio
// 1, offset 0); <dynamics damping> 0.003 on the seven arm joints and 0.3 on
// the two finger joints.
TEST(Urdf, MimicIsACouplerAndDampingAJointDamper) {
  const Model m = load_urdf_model(urdf_file("panda.urdf"));
  int couplers = 0;
  for (const auto& c : m.system.constraints())
    if (c->type() == "coupler") {
      ++couplers;
      EXPECT_EQ(c->name(), "panda_finger_joint2_mimic");
      EXPECT_EQ(c->rows(), 1);
    }
  EXPECT_EQ(couplers, 1);
  std::map<std::string, double> damping;
  for (const auto& f : m.system.forces())
    if (const auto* d = dynamic_cast<const JointDamper*>(f.get()))
      damping[d->name()] = d->damping();
  ASSERT_EQ(damping.size(), 9u);
  for (int i = 1; i <= 7; ++i)
    EXPECT_EQ(damping["panda_joint" + std::to_string(i) + "_damping"], 0.003);
  EXPECT_EQ(damping["panda_finger_joint1_damping"], 0.3);
  EXPECT_EQ(damping["panda_finger_joint2_damping"], 0.3);
  // The follower starts where its leader puts it.
  UrdfOptions o;
  o.joint_positions = {{"panda_finger_joint1", 0.02}};
  o.joint_velocities = {{"panda_finger_joint1", 0.01}};
  const Model open = load_urdf_model(urdf_file("panda.urdf"), o);
  EXPECT_FALSE(open.consistency.moved_given_values());
  const auto [q2, qd2] = joint_value(open.system, open.initial.state, "panda_finger_joint2");
  EXPECT_NEAR(q2, 0.02, 1e-15);
  EXPECT_NEAR(qd2, 0.01, 1e-15);
}

// <limit lower upper> are joint limits by default: the Panda gets a stop
// pair on each of its 7 arm joints and on the leading finger (the other
// follows it through the mimic coupler), at the file's numbers; a YAML
// include's `joint_limits: false` switches them off, said once.
TEST(Urdf, LimitsAreOnByDefaultAndSwitchedOffOnce) {
  const Model on = load_urdf_model(urdf_file("panda.urdf"));
  ASSERT_EQ(on.system.unilateral_constraints().size(), 8u);
  const auto* elbow =
      dynamic_cast<const JointLimit*>(on.system.find_constraint("panda_joint4.limits"));
  ASSERT_NE(elbow, nullptr);
  EXPECT_EQ(elbow->lower(), -3.0718);  // rad, panda.urdf line 124
  EXPECT_EQ(elbow->upper(), -0.0698);
  EXPECT_EQ(on.system.find_constraint("panda_finger_joint2.limits"), nullptr);
  LogCapture log;
  const std::string yaml =
      "include: {urdf: urdf/panda.urdf, joint_limits: false, joint_positions: {panda_joint4: "
      "-2.356}}\n";
  const Model off = load_yaml_model_from_string(yaml, models_file("inline.yaml"));
  EXPECT_TRUE(off.system.unilateral_constraints().empty());
  const std::string text = log.text();
  const std::string notice = "joint limits switched off (joint_limits: false) on: ";
  ASSERT_THAT(text, HasSubstr(notice + "'panda_finger_joint1', "));
  EXPECT_EQ(text.find(notice), text.rfind(notice));  // once
}

// The Panda's zero pose (the URDF reference) is outside joint 4's range
// (-3.0718 .. -0.0698 rad). A stop cannot start violated: every scheme
// refuses the run with one line naming the joint, the limit and the two
// ways out; the models start in the ready pose instead.
TEST(Urdf, AZeroPoseOutsideALimitIsRefusedNamingTheJoint) {
  const Model m = load_urdf_model(urdf_file("panda.urdf"));
  for (const char* name : {"endpoint", "cvode"}) {
    const auto refusal = testing::start_refusal(m, name);
    if (!refusal) {
      ADD_FAILURE() << name << ": the zero pose was accepted";
      continue;
    }
    const std::string& what = *refusal;
    std::cout << "[ message ] " << what << "\n";
    EXPECT_THAT(what, StartsWith("'panda_joint4.limits': the upper limit -0.0698 rad of "
                                 "'panda_joint4' is violated by 0.0698 at t = 0 s"));
    EXPECT_THAT(what, HasSubstr("joint_positions"));
    EXPECT_THAT(what, HasSubstr("include: {joint_limits: false}"));
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(Urdf, DampingOffAndFrictionAreNoticedOnce) {
  LogCapture log;
  UrdfOptions o;
  o.joint_damping = false;
  const Model m = load_urdf_model(urdf_file("panda.urdf"), o);
  EXPECT_TRUE(m.system.forces().empty());
  EXPECT_THAT(log.text(), HasSubstr("joint damping switched off on: 'panda_finger_joint1' (0.3)"));
  const std::string friction = robot(
      {kLinkA, kLinkB,
       R"(<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><dynamics damping="0.1" friction="0.5"/></joint>)"});
  LogCapture log2;
  const Model f = load_urdf_model_from_string(friction, "friction.urdf");
  EXPECT_EQ(f.system.forces().size(), 1u);  // the damper; friction is not modelled
  EXPECT_THAT(log2.text(), HasSubstr("joint friction (<dynamics friction>, a Coulomb force) is "
                                     "not modelled, ignored on: 'j1' (0.5)"));
  // The UR5's zero damping and friction change nothing: no notice.
  LogCapture ur5_log;
  const Model ur5 = load_urdf_model(urdf_file("ur5_robot.urdf"));
  EXPECT_TRUE(ur5.system.forces().empty());
  EXPECT_THAT(ur5_log.text(), Not(HasSubstr("damping")));
  EXPECT_THAT(ur5_log.text(), Not(HasSubstr("friction")));
}

TEST(UrdfErrors, MimicOfAnUnknownJointNamesTheFollower) {
  const std::string msg = error_of(robot(
      {kLinkA, kLinkB,
       R"(<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><mimic joint="nope"/></joint>)"}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_THAT(msg, StartsWith("bad.urdf:4:1: joint 'j1': mimics 'nope', which is not a joint"));
}

// ------------------------------- the Panda's dampers, one YAML line on or off

struct DampedRun {
  RunSummary summary;
  double E0 = 0.0;
  std::vector<double> energy;  // J, after each step
  double worst_balance = 0.0;  // J, max over steps of |dE - the dampers' discrete work|
};

// models/panda_dampers.yaml (the Panda in its "ready" pose, released at rest
// under gravity, its file's dampers on), with its one line
// `joint_damping: true` as it is or turned to false, and its limits off:
// this is about the dampers' work (dead stops take energy too; the Panda
// with its limits is tests/test_contacts.cpp, PandaDampers).
DampedRun run_panda_with_dampers(bool on, double T) {
  std::string yaml = read_text(models_file("panda_dampers.yaml"));
  const std::string limits = "joint_limits: true";
  EXPECT_NE(yaml.find(limits), std::string::npos);
  yaml.replace(yaml.find(limits), limits.size(), "joint_limits: false");
  const std::string line = "joint_damping: true";
  const std::size_t at = yaml.find(line);
  EXPECT_NE(at, std::string::npos);
  if (!on) yaml.replace(at, line.size(), "joint_damping: false");
  const Model m = load_yaml_model_from_string(yaml, models_file("panda_dampers.yaml"));
  EXPECT_EQ(m.system.forces().size(), on ? 9u : 0u);
  testing::Balance rec;
  DampedRun r;
  rec.each = [&](const State& s) { r.energy.push_back(m.system.energy(s.q, s.v)); };
  r.summary = run_endpoint(m.system, m.initial.state, 1e-3, T, m.simulation.energy_scale, &rec);
  r.E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
  r.worst_balance = rec.worst_balance;
  return r;
}

void expect_dampers_dissipate_and_off_conserves(double T) {
  const DampedRun on = run_panda_with_dampers(true, T);
  const DampedRun off = run_panda_with_dampers(false, T);
  ASSERT_TRUE(on.summary.completed && off.summary.completed);
  const double scale = on.summary.energy_scale;
  double largest_rise = -1e300, E = on.E0;
  for (const double e : on.energy) {
    largest_rise = std::max(largest_rise, e - E);
    E = e;
  }
  const double lost = on.E0 - on.energy.back();
  std::cout << "[ measured ] Panda from URDF, " << T << " s at dt = 1e-3: dampers on: energy "
            << "lost " << lost << " J (" << lost / scale << " E_s), largest one-step change "
            << largest_rise << " J, worst |dE - W_dampers| / E_s " << on.worst_balance / scale
            << "; dampers off: max |dE| / E_s = " << off.summary.energy.max_abs
            << ", max |g| on/off = " << on.summary.position.max_abs << " / "
            << off.summary.position.max_abs << "\n";
  // On: every step loses energy (the discrete damper work is -h c qd^2 <= 0).
  EXPECT_LT(largest_rise, 0.0);
  EXPECT_GT(lost, 1e-6 * scale);
  // Each step loses exactly the dampers' discrete work dq . Q(qm, vm).
  EXPECT_LT(on.worst_balance / scale, 1e-12);
  // Off: the same arm conserves it.
  EXPECT_LT(off.summary.energy.max_abs, 1e-10);
  EXPECT_LT(on.summary.position.max_abs, 1e-12);
  EXPECT_LT(off.summary.position.max_abs, 1e-12);
}

TEST(UrdfArms, PandaDampersOnDissipateOffConserve) {
  expect_dampers_dissipate_and_off_conserves(std::max(0.25 * kTimeFactor, 0.1));
}
// CTest label `long`.
TEST(UrdfLong, PandaDampersTenSeconds) { expect_dampers_dissipate_and_off_conserves(10.0); }

// A joint naming a link the robot does not have, beside a self-loop that
// urdfdom would link before refusing the file (and leak: found by
// fuzz/fuzz_urdf_loader), is refused before urdfdom, at the joint.
TEST(UrdfErrors, UnknownLinkOfAJointIsNamedAtTheJoint) {
  const std::string msg =
      error_of(robot({kLinkA, kLinkB, joint("j1", "continuous", "a", "b"),
                      joint("j2", "continuous", "b", "bee"), joint("j3", "continuous", "b", "b")}));
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_EQ(msg, "bad.urdf:5:1: joint 'j2': its child link 'bee' is not a link of the robot");
}

// TinyXML reads past the end of a truncated UTF-8 sequence (found by
// fuzz/fuzz_urdf_loader): such a file is refused first, where the byte is.
TEST(UrdfErrors, InvalidUtf8IsRefusedWhereItIs) {
  const std::string msg = error_of("<robot name=\"r\">\n<link name=\"a\xF0");
  std::cout << "[ message ] " << msg << "\n";
  EXPECT_EQ(msg,
            "bad.urdf:2:14: not valid UTF-8 (byte 0xf0 at byte offset 30): a URDF is UTF-8 text");
}

}  // namespace
}  // namespace hamilton
