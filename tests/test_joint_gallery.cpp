// models/joint_gallery.yaml, the documented YAML example of every joint type
// (docs/rigid-bodies-and-joints.md): it loads consistent as written, runs
// with the energy kept, and each joint's reported coordinates and rates
// agree with what the bodies' poses say (closed-form kinematics of each
// joint's frames), while the joints without coordinates hold their rows.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>

#include "hamilton/errors.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/simulation.hpp"

namespace hamilton {
namespace {

using ::testing::HasSubstr;

constexpr double kTol = 1e-12;
// Unoptimised builds (the Debug + ASan job, about 80 times slower) run
// 0.1 s instead of 1 s: the same code paths.
// What the swinging joints must have turned by then (measured at 0.1 s:
// 0.052 rad for the ball joint, 0.077 rad for the universal).
#ifdef NDEBUG
constexpr double kDuration = 1.0;
constexpr double kSwing = 0.1;  // rad
#else
constexpr double kDuration = 0.1;
constexpr double kSwing = 0.02;  // rad
#endif

TEST(JointGallery, EveryJointTypeLoadsRunsAndReportsItsCoordinates) {
  Simulation sim = Simulation::load(HAMILTON_MODELS_DIR "/joint_gallery.yaml");
  std::set<std::string> types;
  for (const auto& c : sim.system().constraints()) types.insert(std::string(c->type()));
  for (const char* t : {"spherical", "universal", "revolute", "fixed", "distance", "prismatic",
                        "cylindrical", "planar", "point_on_surface", "coupler"})
    EXPECT_TRUE(types.count(t)) << t;

  ASSERT_TRUE(sim.run(kDuration).completed());  // steps of dt = 1e-3
  EXPECT_LT(std::abs(sim.energy_change()), 1e-12);
  EXPECT_LT(sim.position_residuals().cwiseAbs().maxCoeff(), kTol);

  // Spherical: the rotation vector of the bob's orientation (world frames).
  const JointState ball = sim.joint_state("ball_joint");
  ASSERT_EQ(ball.position.size(), 3);
  EXPECT_LT((rotation_from_axis_angle(ball.position, ball.position.norm()) -
             sim.body_state("ball_bob").orientation)
                .norm(),
            kTol);
  EXPECT_GT(ball.position.norm(), kSwing);  // it swung
  // Universal: R = Rx(angle_x) Ry(angle_y).
  const JointState hooke = sim.joint_state("hooke");
  ASSERT_EQ(hooke.position.size(), 2);
  const Matrix3 Rxy = rotation_from_axis_angle(Vector3::UnitX(), hooke.position[0]) *
                      rotation_from_axis_angle(Vector3::UnitY(), hooke.position[1]);
  EXPECT_LT((Rxy - sim.body_state("cross_bob").orientation).norm(), kTol);
  EXPECT_GT(std::abs(hooke.position[0]) + std::abs(hooke.position[1]), kSwing);
  // Revolute about -y (frame x = e_x, y = e_z): angle = atan2(R_20, R_00),
  // rate = -w_y.
  const BodyState arm = sim.body_state("arm");
  const JointState hinge = sim.joint_state("hinge");
  EXPECT_NEAR(hinge.position[0], std::atan2(arm.orientation(2, 0), arm.orientation(0, 0)), kTol);
  // The two readings differ by the hinge's velocity-constraint residual,
  // which the endpoint scheme holds to about 1e-12 here, not to round-off.
  const Vector gv = sim.velocity_residuals();
  double hinge_gv = 0.0;
  for (int r = 0; r < sim.system().constraint_count(); ++r)
    if (sim.system().constraint_origin(r).component == "hinge")
      hinge_gv = std::max(hinge_gv, std::abs(gv[r]));
  std::cout << "[ measured ] hinge max |G v + g_t| " << hinge_gv << "\n";
  EXPECT_NEAR(hinge.rate[0], -arm.angular_velocity.y(), kTol + 2 * hinge_gv);
  // Fixed: the tip keeps its place on the arm; distance: the bob 0.5 m from it.
  const BodyState tip = sim.body_state("arm_tip");
  EXPECT_LT((tip.position - (Vector3(4, 0, 0) + arm.orientation * Vector3(0.6, 0, 0))).norm(),
            kTol);
  EXPECT_LT((tip.orientation - arm.orientation).norm(), kTol);
  EXPECT_NEAR((sim.body_state("bob").position - tip.position).norm(), 0.5, kTol);
  // Prismatic along z from the anchor at z = 0: displacement = z.
  const BodyState slider = sim.body_state("slider");
  EXPECT_NEAR(sim.joint_state("rail").position[0], slider.position.z(), kTol);
  EXPECT_NEAR(sim.joint_state("rail").rate[0], slider.velocity.z(), kTol);
  EXPECT_GT(std::abs(slider.position.z()), 0.01);  // the spring sagged
  // Cylindrical along x (frame x = e_y, y = e_z): displacement = x - 8,
  // angle = atan2(R_21, R_11), rate = w_x.
  const BodyState sleeve = sim.body_state("sleeve");
  const JointState shaft = sim.joint_state("shaft");
  ASSERT_EQ(shaft.position.size(), 2);
  EXPECT_NEAR(shaft.position[0], sleeve.position.x() - 8.0, kTol);
  EXPECT_NEAR(shaft.rate[0], 0.5, kTol);  // nothing acts along the shaft
  EXPECT_NEAR(shaft.position[1], std::atan2(sleeve.orientation(2, 1), sleeve.orientation(1, 1)),
              kTol);
  EXPECT_NEAR(shaft.rate[1], sleeve.angular_velocity.x(), kTol);
  // Planar with normal z (frame x = e_x, y = e_y): the frame point sits
  // 0.3 m behind the puck's origin along its own x.
  const BodyState puck = sim.body_state("puck");
  const JointState table = sim.joint_state("table");
  ASSERT_EQ(table.position.size(), 3);
  const Vector3 p = puck.position + puck.orientation * Vector3(-0.3, 0, 0) - Vector3(10, 0, 0);
  EXPECT_NEAR(table.position[0], p.x(), kTol);
  EXPECT_NEAR(table.position[1], p.y(), kTol);
  EXPECT_NEAR(table.position[2], std::atan2(puck.orientation(1, 0), puck.orientation(0, 0)), kTol);
  EXPECT_NEAR(table.rate[2], puck.angular_velocity.z(), kTol);
  EXPECT_NEAR(puck.position.z(), 0.0, kTol);
  // Point on the sphere of radius 0.5 about (12, 0, 0).
  EXPECT_NEAR((sim.body_state("bead").position - Vector3(12, 0, 0)).norm(), 0.5, kTol);
  // Coupler theta_b = -theta_a / 2 (modulo pi, the wrap of ratio 1/2).
  const JointState a = sim.joint_state("axle_a"), b = sim.joint_state("axle_b");
  EXPECT_NEAR(std::remainder(b.position[0] + 0.5 * a.position[0], M_PI), 0.0, kTol);
  // The endpoint scheme holds the rows at step ends; their rate form only to
  // O(dt^2) (docs/theory.md: the velocity constraint is not enforced).
  EXPECT_NEAR(b.rate[0] + 0.5 * a.rate[0], 0.0, 1e-5);
  EXPECT_NEAR(a.rate[0], sim.body_state("gear_a").angular_velocity.z(), kTol);
  // The joints with no coordinates of their own say so.
  for (const char* none : {"weld", "string", "on_ball", "gears"}) {
    try {
      (void)sim.joint_state(none);
      ADD_FAILURE() << none << " reported coordinates";
    } catch (const ModelError& e) {
      EXPECT_THAT(e.what(), HasSubstr("has no joint coordinates")) << none;
    }
  }
  std::printf("[ measured ] joint gallery, %ld steps: |dE|/E_s %.2e, max |g| %.2e\n", sim.steps(),
              sim.energy_change(), sim.position_residuals().cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace hamilton
