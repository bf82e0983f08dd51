// Unit tests for the pivot session's grasp (pivot_session.h): the measured r and d0 planned with and
// carried by each observation, the configured tool without a measurement, and grasp/measure off
// (at start-up and between goals), against the fake ports (session_test_ports.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "session_test_ports.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::session_test;

// ---- The measured grasp ----------------------------------------------------------------------------
TEST_F(SessionTest, AMeasuredGraspOffTheConfigurationIsPlannedWithAndCarriedByEachObservation) {
  ports.radius_reading = tagReading(0.104, 0.0015);  // configured 0.084
  // Six rests on the tool, as three attempts' grips and releases give: the force rises at 18.6 mm
  // (10 % per 0.25 mm); with the finger error of 0.1 mm per go, six fix d0 within 0.1 mm.
  ports.rests = {{0.0171, 60.0}, {0.0181, 20.0}, {0.0171, 60.0}, {0.0181, 20.0}, {0.0171, 60.0}, {0.0181, 20.0}};
  const SessionOutcome out = run(goal(0.79, 8));
  ASSERT_EQ(out.end, SessionOutcome::kSucceeded) << out.message;
  ASSERT_FALSE(ports.grasps_used.empty());
  EXPECT_TRUE(ports.grasps_used.back().radius_measured);
  EXPECT_DOUBLE_EQ(ports.grasps_used.back().radius, 0.104);
  EXPECT_TRUE(ports.grasps_used.back().d0_measured);
  EXPECT_NEAR(ports.grasps_used.back().d0, 0.0186, 1e-9);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, 0.104);
  EXPECT_NEAR(ports.requests.front().grasp_d0, 0.0186, 1e-9);
  ASSERT_FALSE(ports.received.empty());
  for (const FrictionObservation& o : ports.received) {
    EXPECT_DOUBLE_EQ(o.grasp_radius, 0.104);
    EXPECT_NEAR(o.grasp_d0, 0.0186, 1e-9);
  }
}

TEST_F(SessionTest, WithoutAGraspMeasurementTheConfiguredToolIsUsedWithAWarningNamingIt) {
  ports.radius_reading = GraspOffsetReading{};
  ports.radius_reading.message = "the tag's centre lies 0.005 m from the pivot axis";
  const SessionOutcome out = run(goal(0.79, 8));
  ASSERT_EQ(out.end, SessionOutcome::kSucceeded) << out.message;
  for (const GraspState& g : ports.grasps_used) EXPECT_FALSE(g.radius_measured);  // the news, not a change
  ASSERT_FALSE(ports.grasps_used.empty());
  EXPECT_NE(ports.grasps_used.back().message.find("0.005 m from the pivot axis"), std::string::npos);
  EXPECT_DOUBLE_EQ(session.grasp().radius, settings().grasp.radius);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, settings().grasp.radius);
  ASSERT_FALSE(ports.warnings.empty());
  EXPECT_NE(ports.warnings.front().find("0.005 m from the pivot axis"), std::string::npos) << ports.warnings.front();
  EXPECT_NE(ports.warnings.front().find("tool/radius"), std::string::npos) << ports.warnings.front();
}

TEST_F(SessionTest, AGraspMeasurementSwitchedOffLeavesTheConfiguredTool) {
  PivotSessionSettings s = settings();
  s.measure_grasp = false;
  PivotSession off(ports, s);
  ports.session = &off;
  ports.radius_reading = tagReading(0.104, 0.0015);
  off.begin(goal(0.79, 8));
  ASSERT_EQ(off.run().end, SessionOutcome::kSucceeded);
  // The node hears the configured grasp at the goal's start (its envelope), and nothing else.
  ASSERT_EQ(ports.grasps_used.size(), 1u);
  EXPECT_FALSE(ports.grasps_used.front().radius_measured);
  EXPECT_DOUBLE_EQ(ports.grasps_used.front().radius, s.grasp.radius);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, s.grasp.radius);
}

TEST_F(SessionTest, MeasurementTurnedOffBetweenGoalsForgetsTheMeasuredGrasp) {
  // grasp/measure switched off while the stack runs (dynamic_reconfigure): the next goal starts with
  // the configured tool again, and says so; switched back on, readings count again.
  ports.radius_reading = tagReading(0.104, 0.0015);
  ASSERT_EQ(run(goal(0.79, 8)).end, SessionOutcome::kSucceeded);
  ASSERT_TRUE(session.grasp().radius_measured);
  session.setMeasureGrasp(false);
  ports.grasps_used.clear();
  ports.infos.clear();
  ASSERT_EQ(run(goal(0.3, 8)).end, SessionOutcome::kSucceeded);
  ASSERT_FALSE(ports.grasps_used.empty());
  EXPECT_FALSE(ports.grasps_used.front().radius_measured);
  EXPECT_DOUBLE_EQ(ports.grasps_used.front().radius, settings().grasp.radius);
  for (const PlanRequest& q : ports.requests) EXPECT_DOUBLE_EQ(q.grasp_radius, settings().grasp.radius);
  EXPECT_TRUE(std::any_of(ports.infos.begin(), ports.infos.end(), [](const std::string& l) {
    return l.find("measurement off") != std::string::npos;
  }));
  session.setMeasureGrasp(true);
  ASSERT_EQ(run(goal(0.79, 8)).end, SessionOutcome::kSucceeded);
  EXPECT_TRUE(session.grasp().radius_measured);
  EXPECT_DOUBLE_EQ(session.grasp().radius, 0.104);
}
