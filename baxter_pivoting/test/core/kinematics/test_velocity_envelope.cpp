// The velocity envelope table (velocity_envelope.h): conservative between angles, a plan exactly at
// the limit passes, the stop of an action from it; and the planner planning within it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/planner/pivot_planner.h"

using namespace baxter_pivoting;

TEST(VelocityEnvelopeTable, ConservativeBetweenAnglesAndEndValuesBeyond) {
  const VelocityEnvelope e({0.0, 0.5, 1.0}, {20.0, 15.0, 10.0}, {12.0, 14.0, 9.0});
  EXPECT_DOUBLE_EQ(e.limit(0.0, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(e.limit(0.5, 1.0), 15.0);
  EXPECT_DOUBLE_EQ(e.limit(0.25, 1.0), 15.0);   // the smaller neighbour
  EXPECT_DOUBLE_EQ(e.limit(0.25, -1.0), 12.0);  // the other direction's table
  EXPECT_DOUBLE_EQ(e.limit(-0.3, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(e.limit(1.7, -1.0), 9.0);
  EXPECT_DOUBLE_EQ(e.minimum(1.0), 10.0);
  EXPECT_DOUBLE_EQ(e.minimum(-1.0), 9.0);
}

TEST(VelocityEnvelopeTable, APlanExactlyAtTheLimitIsDeliverable) {
  // Issue 13: "asked for 21 rad/s but the arm delivers at most 21 rad/s".
  const VelocityEnvelope e({0.0, 1.0}, {21.0, 21.0}, {21.0, 21.0});
  EXPECT_TRUE(e.allows(0.3, 21.0));
  EXPECT_TRUE(e.allows(0.3, -21.0));
  EXPECT_TRUE(e.allows(0.3, 21.0 * (1.0 + 1e-9)));  // a rounding error above it
  EXPECT_FALSE(e.allows(0.3, 21.01));
  EXPECT_FALSE(e.allows(0.3, -21.01));
  EXPECT_TRUE(VelocityEnvelope().allows(0.3, 1e6));  // empty: no limit
  EXPECT_FALSE(VelocityEnvelope().allows(0.3, NAN));
  EXPECT_FALSE(e.allows(NAN, 1.0));
  // The same comparison for a plain limit (the executor's stage1/max_initial_velocity).
  EXPECT_TRUE(withinVelocityLimit(21.0, 21.0));
  EXPECT_TRUE(withinVelocityLimit(-21.0, 21.0));
  EXPECT_FALSE(withinVelocityLimit(21.001, 21.0));
  EXPECT_FALSE(withinVelocityLimit(NAN, 21.0));
}

TEST(VelocityEnvelopeTable, BadTablesAreRejected) {
  EXPECT_THROW(VelocityEnvelope({}, {}, {}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 0.0}, {1, 1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 1.0}, {1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 1.0}, {1, -1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, NAN}, {1, 1}, {1, 1}), std::invalid_argument);
}

TEST(VelocityEnvelopeTable, AMarginScalesEveryLimitAndKeepsTheRest) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.scaleLimits(0.97);
  EXPECT_NEAR(e.limit(0.0, 1.0), 19.4, 1e-12);
  EXPECT_NEAR(e.limit(0.5, -1.0), 11.64, 1e-12);
  EXPECT_FALSE(e.allows(0.0, 20.0));
  EXPECT_DOUBLE_EQ(e.stopDeceleration(0.0, 1.0, 0.0), 1200.0);
  EXPECT_THROW(e.scaleLimits(0.0), std::invalid_argument);
  EXPECT_THROW(e.scaleLimits(1.5), std::invalid_argument);
}

TEST(VelocityEnvelopeTable, TheStopOfAnActionIsTheTablesWhenAskedAndItHasOne) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  const StopProfile configured = StopProfile::finite(900.0);
  EXPECT_DOUBLE_EQ(stopFor(e, false, configured, 0.5, 5.0).deceleration, 900.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, configured, 0.5, 5.0).deceleration, 1000.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, configured, 0.5, -5.0).deceleration, 1100.0);
  EXPECT_DOUBLE_EQ(stopFor(VelocityEnvelope({0.0}, {1.0}, {1.0}), true, configured, 0.0, 1.0).deceleration, 900.0);
  EXPECT_TRUE(stopFor(e, false, StopProfile::instantaneous(), 0.0, 1.0).isInstantaneous());
}

TEST(VelocityEnvelopeTable, TheStopOfAnActionCarriesTheTablesSplit) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.setStopShares({0.2, 0.25}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1});
  const StopProfile s = stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0);
  EXPECT_DOUBLE_EQ(s.turn_share, 0.35);
  EXPECT_DOUBLE_EQ(s.along_share, 1.1);
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.0, 5.0).along_share, 0.1);
  // Not from the envelope, or dropped (release/stop_split false): the configured stop, all across.
  EXPECT_DOUBLE_EQ(stopFor(e, false, StopProfile::finite(900.0), 0.5, -5.0).along_share, 0.0);
  e.clearStopShares();
  EXPECT_FALSE(e.hasStopShares());
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).along_share, 0.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).deceleration, 1100.0);
  EXPECT_THROW(e.setStopShares({0.2}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1}), std::invalid_argument);
  EXPECT_THROW(e.setStopShares({0.2, NAN}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1}), std::invalid_argument);
}

TEST(VelocityEnvelopeTable, TheStopOfAnActionCarriesTheRampWhereAGripIsConfigured) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.setRampAccelerations({80.0, 75.0}, {70.0, 65.0});
  const StopProfile gripped = StopProfile::finite(900.0).withRamp(0.0, 0.016);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.5, -5.0).ramp_acceleration, 65.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.0, 5.0).ramp_acceleration, 80.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.0, 5.0).grip_distance, 0.016);
  // No grip configured (release/ramp_slip false, or no executor): no ramp; not from the envelope:
  // the configured one.
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).ramp_acceleration, 0.0);
  EXPECT_DOUBLE_EQ(stopFor(e, false, gripped, 0.5, -5.0).ramp_acceleration, 0.0);
  EXPECT_THROW(e.setRampAccelerations({80.0}, {70.0, 65.0}), std::invalid_argument);
  EXPECT_THROW(e.setRampAccelerations({80.0, -1.0}, {70.0, 65.0}), std::invalid_argument);
  EXPECT_THROW(e.setRampAccelerations({80.0, INFINITY}, {70.0, 65.0}), std::invalid_argument);
}

// ---- The planner plans within it ------------------------------------------------------------------
TEST(VelocityEnvelopePlanner, ActionsBeyondTheEnvelopeAreNotInTheStatesActionSet) {
  PivotModel<double> model;
  model.friction = FrictionParameters<double>::make(0.00568, 11.976);
  MdpConfig config;
  config.velocities = {0.0, 21.0, 0.28};
  // 12 rad/s towards +theta below 0.5 rad, 6 above.
  config.envelope = VelocityEnvelope({0.0, 0.45, 0.5, 1.75}, {12.0, 12.0, 6.0, 6.0}, {12.0, 12.0, 6.0, 6.0});
  const PivotMdp mdp(config, model);
  const TransitionTable table(mdp);
  for (std::size_t s = 0; s < table.states(); ++s) {
    const double theta = mdp.states().value(s);
    for (std::size_t a = 0; a < table.actions(); ++a) {
      const double v = mdp.actions()[a].velocity;
      if (!config.envelope.allows(theta, v)) {
        EXPECT_TRUE(table.at(s, a).failed()) << theta << " " << v;
      }
    }
  }
  // Without the envelope a fast action from 0 that stays in range succeeds; with it, it fails.
  MdpConfig open = config;
  open.envelope = VelocityEnvelope();
  const PivotMdp open_mdp(open, model);
  const TransitionTable open_table(open_mdp);
  const std::size_t fast = 50 * config.finger_distances.size() + 4;  // 14 rad/s, widest grip
  ASSERT_GT(mdp.actions()[fast].velocity, 12.0);
  EXPECT_FALSE(open_table.at(0, fast).failed());
  EXPECT_TRUE(table.at(0, fast).failed());
}

TEST(VelocityEnvelopePlanner, ThePlannerAnswersWithinTheEnvelopeOrSaysItCannot) {
  PivotModel<double> model;
  model.friction = FrictionParameters<double>::make(0.00568, 11.976);
  PlannerConfig config;
  config.mdp.velocities = {0.0, 21.0, 0.28};
  config.mdp.envelope = VelocityEnvelope({0.0, 1.75}, {9.0, 9.0}, {9.0, 9.0});
  PivotPlanner planner(config, model.tool, model.friction);
  PlanRequest r;
  r.current_angle = 0.0;
  r.target_angle = 0.79;
  const PlanAnswer a = planner.plan(r);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_LE(a.initial_velocity, 9.0 + 1e-9);
  // The same goal without the envelope takes a faster single step.
  PlannerConfig open = config;
  open.mdp.envelope = VelocityEnvelope();
  PivotPlanner open_planner(open, model.tool, model.friction);
  const PlanAnswer b = open_planner.plan(r);
  ASSERT_TRUE(b.success) << b.message;
  EXPECT_GT(b.initial_velocity, 9.0);
  EXPECT_LE(b.steps_to_goal, a.steps_to_goal);
  // An envelope too small for any move from here: no action, with a reason.
  PlannerConfig tiny = config;
  tiny.mdp.envelope = VelocityEnvelope({0.0, 1.75}, {0.1, 0.1}, {0.1, 0.1});
  PivotPlanner tiny_planner(tiny, model.tool, model.friction);
  const PlanAnswer c = tiny_planner.plan(r);
  EXPECT_FALSE(c.success);
  EXPECT_NE(c.message.find("unreachable"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("velocity envelope"), std::string::npos) << c.message;
}
