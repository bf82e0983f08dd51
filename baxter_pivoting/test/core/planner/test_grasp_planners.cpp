// GraspPlanners: a request's grasp planned with that grasp's tool (J, d0, the grips that touch it),
// the configured one by default, friction shared, bad grasps refused with a message.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/planner/grasp_planners.h"
#include "planner_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::testing;

namespace {
PlanRequest request(double current, double target, double r = 0.0, double d0 = 0.0) {
  PlanRequest q;
  q.current_angle = current;
  q.target_angle = target;
  q.grasp_radius = r;
  q.grasp_d0 = d0;
  return q;
}
GraspPlanners paperPlanners(int* envelopes = nullptr) {
  const auto m = paperModel();
  return GraspPlanners(paperConfig(), m.tool, m.friction, [envelopes](const ToolParameters&) {
    if (envelopes) ++*envelopes;
    return VelocityEnvelope();
  });
}
}  // namespace

TEST(GraspPlanners, TheConfiguredGraspIsTheConfiguredPlannersAnswer) {
  GraspPlanners p = paperPlanners();
  const auto m = paperModel();
  PivotPlanner alone(paperConfig(), m.tool, m.friction);
  const PlanAnswer a = p.plan(request(0.0, 0.52)), b = alone.plan(request(0.0, 0.52));
  const PlanAnswer c = p.plan(request(0.0, 0.52, m.tool.radius, m.tool.d0));
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_EQ(a.initial_velocity, b.initial_velocity);
  EXPECT_EQ(a.finger_distance, b.finger_distance);
  EXPECT_EQ(c.initial_velocity, a.initial_velocity);
  EXPECT_EQ(p.graspsBuilt(), 0u);
}

TEST(GraspPlanners, ALongerGraspPlansWithItsOwnInertia) {
  GraspPlanners p = paperPlanners();
  const auto m = paperModel();
  const PlanAnswer configured = p.plan(request(0.0, 0.52));
  const PlanAnswer longer = p.plan(request(0.0, 0.52, m.tool.radius + 0.02));
  ASSERT_TRUE(longer.success) << longer.message;
  EXPECT_EQ(p.graspsBuilt(), 1u);
  // The same action turns a tool of larger J = I + m r^2 less far: the predictions differ.
  ToolParameters t = m.tool;
  t.radius += 0.02;
  PivotPlanner direct(paperConfig(), t, m.friction);
  const PlanAnswer expected = direct.plan(request(0.0, 0.52));
  EXPECT_EQ(longer.initial_velocity, expected.initial_velocity);
  EXPECT_EQ(longer.finger_distance, expected.finger_distance);
  EXPECT_TRUE(longer.initial_velocity != configured.initial_velocity ||
              longer.finger_distance != configured.finger_distance);
  // Asked again: the planner kept, nothing rebuilt.
  p.plan(request(0.0, 0.52, m.tool.radius + 0.02));
  EXPECT_EQ(p.graspsBuilt(), 1u);
}

TEST(GraspPlanners, AThinnerToolDropsTheGripsThatNoLongerTouchIt) {
  GraspPlanners p = paperPlanners();
  const double thin = 0.0185;  // the grid's 18.7 mm no longer touches
  for (double target : {0.3, 0.52, 0.79, 1.0}) {
    const PlanAnswer a = p.plan(request(0.0, target, 0.0, thin));
    ASSERT_TRUE(a.success) << a.message;
    EXPECT_LT(a.finger_distance, thin);
  }
}

TEST(GraspPlanners, TheFrictionFollowsToEveryGrasp) {
  GraspPlanners p = paperPlanners();
  const auto m = paperModel();
  p.plan(request(0.0, 0.52, m.tool.radius + 0.01));
  p.setFriction(FrictionParameters<double>::make(0.01, 8.0));
  ToolParameters t = m.tool;
  t.radius += 0.01;
  PivotPlanner direct(paperConfig(), t, FrictionParameters<double>::make(0.01, 8.0));
  EXPECT_EQ(p.plan(request(0.0, 0.52, t.radius)).initial_velocity, direct.plan(request(0.0, 0.52)).initial_velocity);
  EXPECT_EQ(p.friction().mu, 0.01);
}

TEST(GraspPlanners, ABadGraspIsRefusedWithAMessageAndThePlannerServesOn) {
  GraspPlanners p = paperPlanners();
  for (auto bad : {std::make_pair(std::nan(""), 0.0), std::make_pair(-0.1, 0.0), std::make_pair(0.0, 0.5),
                   std::make_pair(0.0, 0.0150)}) {  // 15 mm: no configured grip touches it
    const PlanAnswer a = p.plan(request(0.0, 0.52, bad.first, bad.second));
    EXPECT_FALSE(a.success);
    EXPECT_NE(a.message.find("grasp"), std::string::npos) << a.message;
  }
  EXPECT_TRUE(p.plan(request(0.0, 0.52)).success);
}

TEST(GraspPlanners, EachGraspsEnvelopeIsComputedOnceAndItsPlansLieWithinIt) {
  const auto m = paperModel();
  PlannerConfig config = paperConfig();
  config.mdp.envelope = VelocityEnvelope({0.0, 2.0}, {20.0, 20.0}, {20.0, 20.0});
  int computed = 0;
  GraspPlanners p(config, m.tool, m.friction, [&computed](const ToolParameters& t) {
    ++computed;
    // A longer grasp's arm gives the tool less: a limit that names the r it was computed for.
    const double limit = 100.0 * t.radius;
    return VelocityEnvelope({0.0, 2.0}, {limit, limit}, {limit, limit});
  });
  EXPECT_EQ(p.envelope(0.0).limit(0.3, 1.0), 20.0);
  EXPECT_EQ(p.envelope(m.tool.radius).limit(0.3, 1.0), 20.0);
  const double r = m.tool.radius + 0.02;
  EXPECT_DOUBLE_EQ(p.envelope(r).limit(0.3, 1.0), 100.0 * r);
  EXPECT_DOUBLE_EQ(p.envelope(r).limit(0.3, -1.0), 100.0 * r);
  EXPECT_EQ(computed, 1);
  // The plan for that grasp lies within the same table, which is not computed again.
  const PlanAnswer a = p.plan(request(0.0, 1.0, r));
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_LE(std::abs(a.initial_velocity), 100.0 * r * (1.0 + kEnvelopeTolerance));
  EXPECT_EQ(computed, 1);
  for (double bad : {std::nan(""), -0.01, 1.5}) EXPECT_THROW(p.envelope(bad), std::invalid_argument);
}
