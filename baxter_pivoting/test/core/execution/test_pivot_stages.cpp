// Stages 1-3 (pivot_stages.h) on the core SimWorld (testing/session_sim_world.h), without the
// session: one pivot's stages in order, the release before the stop, the theta_dot_0 the joints
// delivered, the measured stop, the tool turned; a plan the arm cannot deliver aborts before moving.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "baxter_pivoting/testing/session_sim_world.h"

using namespace baxter_pivoting;
using sim_session::SimSessionWorld;
using sim_session::WorldSpec;

namespace {
PlanAnswer action(double velocity, double distance) {
  PlanAnswer a;
  a.success = true;
  a.initial_velocity = velocity;
  a.finger_distance = distance;
  a.predicted_stop_time = 0.3;
  a.held_at_stop = true;
  return a;
}
}  // namespace

TEST(PivotStages, OnePivotRunsTheThreeStagesAndReportsWhatTheJointsDid) {
  WorldSpec spec;
  spec.velocity_error_sigma = 0.0;
  SimSessionWorld world(spec);
  world.grip();
  const double start = world.trueAngle();
  const PlanAnswer a = action(12.0, 0.0179);
  const PivotStages::Motion motion = world.stages().prepare(start, a, world.tipTPivot());
  EXPECT_GT(motion.profile.ramp_time, 0.0);
  EXPECT_GT(motion.arm_stop_duration, 0.0);
  EXPECT_LT(motion.release_at, 0.0);  // the fingers' command goes out in the cruise
  const std::size_t gos_before = world.gripperCommands.size();
  const ExecutedPivot out = world.stages().execute(motion, a);

  ASSERT_EQ(world.stageTimes.size(), 3u);
  EXPECT_EQ(world.stageTimes[0].second, PivotStage::kAccelerating);
  EXPECT_EQ(world.stageTimes[1].second, PivotStage::kReleasing);
  EXPECT_EQ(world.stageTimes[2].second, PivotStage::kRotating);
  const double stop_at = world.stageTimes[1].first;
  ASSERT_EQ(world.gripperCommands.size(), gos_before + 1);  // the release; held at the stop: no re-grip
  EXPECT_LT(world.gripperCommands.back().first, stop_at);
  EXPECT_NEAR(world.gripperCommands.back().second, sim_session::robotGripper().percentFromDistance(0.0179), 1e-9);
  // The joints delivered the plan's theta_dot_0 (no velocity error in this world), measured.
  EXPECT_NEAR(out.initial_velocity, 12.0, 0.05 * 12.0);
  EXPECT_TRUE(std::isfinite(out.stop.deceleration));
  EXPECT_GT(out.stop.deceleration, 100.0);
  EXPECT_TRUE(std::isfinite(out.stop.release_angle));  // the camera saw the cruise
  EXPECT_GT(world.trueAngle() - start, 0.1);             // the tool turned
}

TEST(PivotStages, APlanTheArmCannotDeliverAbortsBeforeAnythingMoves) {
  SimSessionWorld world(WorldSpec{});
  world.grip();
  try {
    world.stages().prepare(world.trueAngle(), action(80.0, 0.0179), world.tipTPivot());
    FAIL() << "no abort";
  } catch (const SessionAborted& e) {
    EXPECT_NE(e.message.find("is not deliverable from the current pose"), std::string::npos) << e.message;
  }
  EXPECT_TRUE(world.stageTimes.empty());
}
