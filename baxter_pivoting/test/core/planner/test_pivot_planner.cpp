// PivotPlanner::plan: caching (table per model, policy per goal), a friction change, gravity,
// and every kind of bad request answered with success = false and a message naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "baxter_pivoting/planner/pivot_planner.h"
#include "planner_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::testing;

namespace {
PlanRequest request(double current, double target) {
  PlanRequest r;
  r.current_angle = current;
  r.target_angle = target;
  return r;
}

void expectSame(const PlanAnswer& a, const PlanAnswer& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.initial_velocity, b.initial_velocity);
  EXPECT_EQ(a.finger_distance, b.finger_distance);
  EXPECT_EQ(a.predicted_angle, b.predicted_angle);
  EXPECT_EQ(a.steps_to_goal, b.steps_to_goal);
  EXPECT_EQ(a.success_probability, b.success_probability);
}

PivotPlanner paperPlanner() {
  const auto m = paperModel();
  return PivotPlanner(paperConfig(), m.tool, m.friction);
}
}  // namespace

TEST(PlannerPlan, CachingReturnsIdenticalAnswersAndSharesTheTable) {
  PivotPlanner p = paperPlanner();
  const PlanAnswer first = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(first.success) << first.message;
  EXPECT_EQ(p.stats().tables_built, 1u);
  EXPECT_EQ(p.stats().dp_solves, 1u);
  expectSame(p.plan(request(0.0, 0.52)), first);
  EXPECT_EQ(p.stats().answer_cache_hits, 1u);
  // Another start, same goal: same policy; another goal: same table, a new policy.
  ASSERT_TRUE(p.plan(request(0.1, 0.52)).success);
  EXPECT_EQ(p.stats().dp_solves, 1u);
  ASSERT_TRUE(p.plan(request(0.0, 1.0)).success);
  ASSERT_TRUE(p.plan(request(0.3, 1.0)).success);
  EXPECT_EQ(p.stats().tables_built, 1u);
  EXPECT_EQ(p.stats().dp_solves, 2u);
  // A fresh planner (nothing cached) gives the very same answer.
  PivotPlanner fresh = paperPlanner();
  expectSame(fresh.plan(request(0.0, 0.52)), first);
}

TEST(PlannerPlan, NewFrictionRebuildsAndChangesTheAnswer) {
  PivotPlanner p = paperPlanner();
  const PlanAnswer before = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(before.success);
  p.setFriction(FrictionParameters<double>::make(0.00568, 11.976));  // the same estimate: nothing to do
  p.plan(request(0.0, 0.52));
  EXPECT_EQ(p.stats().tables_built, 1u);
  p.setFriction(FrictionParameters<double>::make(0.004, 8.0));
  const PlanAnswer after = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(after.success) << after.message;
  EXPECT_EQ(p.stats().tables_built, 2u);
  EXPECT_EQ(p.stats().dp_solves, 2u);
  EXPECT_DOUBLE_EQ(after.mu, 0.004);
  EXPECT_DOUBLE_EQ(after.xi, 8.0);
  EXPECT_TRUE(after.initial_velocity != before.initial_velocity || after.finger_distance != before.finger_distance);
  // The new answer is right for the new model.
  PivotModel<double> m = paperModel();
  m.friction = FrictionParameters<double>::make(0.004, 8.0);
  EXPECT_NEAR(simulate(m, 0.0, after.initial_velocity, after.finger_distance).final_angle, 0.52, 0.1);
  // A bad estimate is refused and the old one kept.
  EXPECT_THROW(p.setFriction(FrictionParameters<double>::make(-1.0, 8.0)), std::invalid_argument);
  EXPECT_DOUBLE_EQ(p.friction().mu, 0.004);
}

TEST(PlannerPlan, GravityFromTheRequestOrTheConfig) {
  const auto m = paperModel();
  PlannerConfig c = paperConfig();
  c.gravity = {-9.81, 0.0};
  PivotPlanner p(c, m.tool, m.friction);
  PlanRequest r = request(0.0, 0.79);
  const PlanAnswer configured = p.plan(r);  // NaN gravity: the configured -9.81
  ASSERT_TRUE(configured.success) << configured.message;
  const PivotModel<double> vertical = paperModel(-9.81);
  const auto outcome = simulate(vertical, 0.0, configured.initial_velocity, configured.finger_distance);
  EXPECT_NEAR(outcome.final_angle, configured.predicted_angle, 1e-9);  // reported with the core's default step
  EXPECT_EQ(configured.held_at_stop, outcome.outcome == PivotOutcome::kHeld);
  if (configured.steps_to_goal == 1) {
    EXPECT_NEAR(outcome.final_angle, 0.79, 0.1);
  }
  r.gravity = 0.0;
  const PlanAnswer horizontal = p.plan(r);
  ASSERT_TRUE(horizontal.success);
  EXPECT_EQ(p.stats().tables_built, 2u);
  EXPECT_TRUE(horizontal.held_at_stop);
  // The request's gravity was used: the same plan in the horizontal plane predicts another angle.
  EXPECT_NEAR(horizontal.predicted_angle,
              simulate(paperModel(), 0.0, horizontal.initial_velocity, horizontal.finger_distance).final_angle, 1e-12);
  EXPECT_GT(std::abs(horizontal.predicted_angle -
                     simulate(vertical, 0.0, horizontal.initial_velocity, horizontal.finger_distance).final_angle), 1e-3);
}

TEST(PlannerPlan, AlreadyThereIsZeroSteps) {
  PivotPlanner p = paperPlanner();
  const PlanAnswer a = p.plan(request(0.5, 0.52));
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.steps_to_goal, 0);
  EXPECT_EQ(a.initial_velocity, 0.0);
  EXPECT_DOUBLE_EQ(a.predicted_angle, 0.5);
}

TEST(PlannerPlan, OffGridCurrentAngleIsPredictedExactly) {
  PivotPlanner p = paperPlanner();
  const PlanAnswer a = p.plan(request(0.123, 0.9));
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_NEAR(simulatedFinalAngle(paperModel(), 0.123, a.initial_velocity, a.finger_distance), a.predicted_angle, 1e-9);
  if (a.steps_to_goal == 1) {
    EXPECT_NEAR(a.predicted_angle, 0.9, 0.1);
  }
}

TEST(PlannerPlan, BadRequestsNameTheProblemAndLeaveThePlannerServing) {
  PivotPlanner p = paperPlanner();
  const PlanAnswer good = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(good.success);
  struct Case {
    PlanRequest r;
    const char* expect;
  };
  std::vector<Case> cases;
  cases.push_back({request(std::nan(""), 0.52), "current_angle must be finite"});
  cases.push_back({request(0.0, std::numeric_limits<double>::infinity()), "target_angle must be finite"});
  cases.push_back({request(-3.2, 0.52), "current_angle must satisfy |x| <= pi rad (got -3.2)"});
  cases.push_back({request(4.0, 0.52), "current_angle must satisfy |x| <= pi rad (got 4)"});
  cases.push_back({request(0.0, 2.0), "target_angle 2 rad is outside the state range"});
  Case c{request(0.0, 0.52), "tolerance must be >= 0"};
  c.r.tolerance = -0.1;
  cases.push_back(c);
  c = {request(0.0, 0.52), "wider than the state range"};
  c.r.tolerance = 2.0;
  cases.push_back(c);
  c = {request(0.0, 0.52), "unknown method 'sarsa'"};
  c.r.method = "sarsa";
  cases.push_back(c);
  c = {request(0.0, 0.52), "g_p"};
  c.r.gravity = 20.0;
  cases.push_back(c);
  c = {request(0.0, 0.52), "direction"};
  c.r.gravity = 1.0;
  c.r.gravity_direction = std::nan("");
  cases.push_back(c);
  for (double direction : {7.0, -6.3, 1e300, -std::numeric_limits<double>::infinity()}) {
    c = {request(0.0, 0.52), "gravity_direction must satisfy |x| <= 2 pi"};
    c.r.gravity = -9.81;
    c.r.gravity_direction = direction;
    cases.push_back(c);
  }
  c = {request(0.0, 0.52), "gravity_direction must satisfy |x| <= 2 pi"};  // even when the gravity is unused
  c.r.gravity_direction = 100.0;
  cases.push_back(c);
  cases.push_back({request(1.0, 0.3), "unreachable"});
  c = {request(1.0, 0.3), "unreachable"};
  c.r.method = "q_learning";
  cases.push_back(c);
  for (const Case& k : cases) {
    const PlanAnswer a = p.plan(k.r);
    EXPECT_FALSE(a.success) << k.expect;
    EXPECT_NE(a.message.find(k.expect), std::string::npos) << "message: " << a.message << " expected: " << k.expect;
  }
  expectSame(p.plan(request(0.0, 0.52)), good);
}

TEST(PlannerPlan, UnderTrainedQLearningSaysSo) {
  const auto m = paperModel();
  PlannerConfig c = paperConfig();
  c.q_learning.max_episodes = 1;
  c.q_learning.epsilon = 0.0;  // pure greedy from an all-zero table: action 0 forever
  PivotPlanner p(c, m.tool, m.friction);
  PlanRequest r = request(0.0, 0.52);
  r.method = "q_learning";
  const PlanAnswer a = p.plan(r);
  EXPECT_FALSE(a.success);
  EXPECT_NE(a.message.find("max_episodes"), std::string::npos) << a.message;
}

TEST(PlannerPlan, InvalidConfigurationIsRejected) {
  const auto m = paperModel();
  PlannerConfig c = paperConfig();
  c.method = "sarsa";
  EXPECT_THROW(PivotPlanner(c, m.tool, m.friction), std::invalid_argument);
  c = paperConfig();
  c.q_learning.gamma = 1.0;
  EXPECT_THROW(PivotPlanner(c, m.tool, m.friction), std::invalid_argument);
  c = paperConfig();
  c.noise.samples = 0;
  EXPECT_THROW(PivotPlanner(c, m.tool, m.friction), std::invalid_argument);
}

TEST(PlannerPlan, NegativeVelocitiesInTheConfigReachLowerTargets) {
  const auto m = paperModel();
  PlannerConfig c = paperConfig();
  c.mdp.velocities = {-15.0, 15.0, 0.5};
  PivotPlanner p(c, m.tool, m.friction);
  for (const char* method : {"dp", "q_learning"}) {
    PlanRequest r = request(1.0, 0.3);
    r.method = method;
    const PlanAnswer a = p.plan(r);
    ASSERT_TRUE(a.success) << method << ": " << a.message;
    EXPECT_LT(a.initial_velocity, 0.0) << method;
    if (a.steps_to_goal == 1) {
      EXPECT_NEAR(simulatedFinalAngle(m, 1.0, a.initial_velocity, a.finger_distance), 0.3, 0.1) << method;
    }
  }
}

TEST(PlannerPlan, FarthestFingerDistanceIsMaximinWithTiesToTheFirmest) {
  const std::vector<double> d{0.0171, 0.0175, 0.0179, 0.0183, 0.0187};
  EXPECT_EQ(farthestFingerDistance(d, {0.0171}), 0.0187);
  EXPECT_EQ(farthestFingerDistance(d, {0.0187}), 0.0171);
  EXPECT_EQ(farthestFingerDistance(d, {0.0171, 0.0187}), 0.0179);
  EXPECT_EQ(farthestFingerDistance(d, {0.0179}), 0.0171);  // 0.0171 and 0.0187 tie: the firmest
  EXPECT_EQ(farthestFingerDistance(d, {}), 0.0171);
  EXPECT_TRUE(std::isnan(farthestFingerDistance({}, {0.0171})));
}

TEST(PlannerPlan, ExploreAwayFromRestrictsTheFirstStepsFingerDistance) {
  // Every distance may be a probe here (the loss-of-contact limit is the next test's subject).
  PlannerConfig c = paperConfig();
  c.noise.max_contact_loss = 1.0;
  c.noise.max_probe_contact_loss = 1.0;
  const auto model = paperModel();
  PivotPlanner p(c, model.tool, model.friction);
  const PlanAnswer free = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(free.success) << free.message;
  ASSERT_EQ(free.steps_to_goal, 1);
  // 18.3 and 18.7 mm reach 0.52 rad in one step; with the 0.5 mm finger error 18.7 mm loses the
  // tool 34 % of the time (18.3 mm: 11.5 %), which makes 18.3 mm the likelier to succeed.
  ASSERT_EQ(free.finger_distance, 0.0183);
  EXPECT_NEAR(free.contact_loss_probability, 0.1150697, 1e-6);
  PlanRequest away = request(0.0, 0.52);
  away.explore_away_from = {free.finger_distance};
  const PlanAnswer a = p.plan(away);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_EQ(a.finger_distance, 0.0171);
  EXPECT_EQ(a.steps_to_goal, 2);  // the firmest grip cannot reach 0.52 rad in one step at 15 rad/s
  EXPECT_NE(a.message.find("for identification"), std::string::npos) << a.message;
  // The answer is the model's prediction for that action, and leaves the unrestricted one alone.
  const auto m = paperModel();
  EXPECT_NEAR(a.predicted_angle, simulate(m, 0.0, a.initial_velocity, a.finger_distance).final_angle, 1e-9);
  EXPECT_LT(a.predicted_angle, 0.52 - 0.1);
  expectSame(p.plan(request(0.0, 0.52)), free);
  // Both ends tried: the middle.
  away.explore_away_from = {0.0171, 0.0187};
  EXPECT_EQ(p.plan(away).finger_distance, 0.0179);
}

TEST(PlannerPlan, TheIdentificationProbeIsTheWidestGripThatKeepsTheTool) {
  const auto m = paperModel();
  struct Case {
    double sigma, limit, expected;
  };
  // The loss of contact per distance: 0.1 mm: 18.7 mm 2.3 %, 18.3 mm ~0. 0.5 mm: 18.7 mm 34 %,
  // 18.3 mm 11.5 %, 17.9 mm 2.3 %, 17.5 mm 0.26 %, 17.1 mm 0.02 %.
  const Case cases[] = {{0.0001, 0.05, 0.0187}, {0.0001, 0.01, 0.0183}, {0.0005, 0.05, 0.0179},
                        {0.0005, 0.01, 0.0175}, {0.0005, 1.0, 0.0187}};
  for (const Case& k : cases) {
    PlannerConfig c = paperConfig();
    c.noise.finger_sigma = k.sigma;
    c.noise.max_probe_contact_loss = k.limit;
    PivotPlanner p(c, m.tool, m.friction);
    PlanRequest probe = request(0.0, 0.52);
    probe.explore_away_from = {0.016};  // the closed gripper: the executor's first probe asks for the widest grip
    const PlanAnswer a = p.plan(probe);
    ASSERT_TRUE(a.success) << a.message;
    EXPECT_EQ(a.finger_distance, k.expected) << k.sigma << " " << k.limit;
    EXPECT_LE(a.contact_loss_probability, k.limit) << k.sigma << " " << k.limit;
  }
}

TEST(PlannerPlan, TheRobustChoiceAvoidsALikelyLossOfContact) {
  // 0.1 mm: 0.52 rad in one step from 18.3 mm (v 15: 95.5 % within delta, no loss) or 18.7 mm (a
  // 2.3 % loss): the likelier is chosen, and its loss of contact reported.
  const auto m = paperModel();
  PlannerConfig c = paperConfig();
  c.noise.finger_sigma = 0.0001;
  PivotPlanner p(c, m.tool, m.friction);
  const PlanAnswer a = p.plan(request(0.0, 0.52));
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_LE(a.contact_loss_probability, 0.01);
  EXPECT_LE(a.success_probability, 1.0 - a.contact_loss_probability + 1e-12);
  // Forced to the widest grip (q_learning has no robust choice), the loss is counted in full.
  PlanRequest q = request(0.0, 0.52);
  q.explore_away_from = {0.0171};
  c.noise.max_contact_loss = 1.0;
  c.noise.max_probe_contact_loss = 1.0;
  PivotPlanner unlimited(c, m.tool, m.friction);
  const PlanAnswer wide = unlimited.plan(q);
  ASSERT_EQ(wide.finger_distance, 0.0187);
  EXPECT_NEAR(wide.contact_loss_probability, 0.0227501, 1e-6);
  EXPECT_LE(wide.success_probability, 1.0 - 0.0227501 + 1e-9);
}

// 0 -> 0.85 at the paper's friction on the 21 rad/s grid (Eq. 7), the configured 0.1 mm finger sd:
// one step needs the widest grip (at 21 rad/s 18.3 mm lands at 0.69, 18.7 mm at 0.77), which loses
// the tool 2.3 % of the time (and most of the time if the fingers close 0.2 mm wider than
// configured). With keep_tool_first, two steps at grips that keep it come first, unless max_steps
// allows only one; without it, the shortest plan.
TEST(PlannerPlan, APlanThatKeepsTheToolComesBeforeAShorterOneThatRisksIt) {
  const auto m = paperModel();
  PlannerConfig c = paperConfig(21.0);
  c.noise.finger_sigma = 0.0001;
  c.noise.keep_tool_first = true;
  PivotPlanner keeping(c, m.tool, m.friction);
  const PlanAnswer safe = keeping.plan(request(0.0, 0.85));
  ASSERT_TRUE(safe.success) << safe.message;
  EXPECT_EQ(safe.steps_to_goal, 2) << safe.message;
  EXPECT_LE(safe.contact_loss_probability, c.noise.max_contact_loss);
  EXPECT_NE(safe.message.find("keep the tool"), std::string::npos) << safe.message;
  // Its landing needs one more step that keeps the tool, too.
  PlanRequest next = request(safe.predicted_angle, 0.85);
  const PlanAnswer second = keeping.plan(next);
  ASSERT_TRUE(second.success) << second.message;
  EXPECT_EQ(second.steps_to_goal, 1);
  EXPECT_LE(second.contact_loss_probability, c.noise.max_contact_loss);

  // One attempt left: only the risky grip reaches it, and it is answered.
  PlanRequest one = request(0.0, 0.85);
  one.max_steps = 1;
  const PlanAnswer risky = keeping.plan(one);
  ASSERT_TRUE(risky.success) << risky.message;
  EXPECT_EQ(risky.steps_to_goal, 1);
  EXPECT_EQ(risky.finger_distance, 0.0187);
  EXPECT_NEAR(risky.contact_loss_probability, 0.0227501, 1e-6);
  // max_steps 2 fits the plan that keeps the tool (and the cache tells the requests apart).
  PlanRequest two = request(0.0, 0.85);
  two.max_steps = 2;
  expectSame(keeping.plan(two), safe);

  // The paper's objective: the shortest plan, whatever max_steps allows.
  c.noise.keep_tool_first = false;
  PivotPlanner shortest(c, m.tool, m.friction);
  const PlanAnswer paper = shortest.plan(request(0.0, 0.85));
  ASSERT_TRUE(paper.success) << paper.message;
  EXPECT_EQ(paper.steps_to_goal, 1);
  EXPECT_EQ(paper.finger_distance, 0.0187);

  // No grip keeps the tool (a limit of 0): the shortest plan, as before.
  c.noise.keep_tool_first = true;
  c.noise.max_contact_loss = 0.0;
  PivotPlanner none(c, m.tool, m.friction);
  const PlanAnswer fallback = none.plan(request(0.0, 0.85));
  ASSERT_TRUE(fallback.success) << fallback.message;
  EXPECT_EQ(fallback.steps_to_goal, 1);

  PlanRequest bad = request(0.0, 0.85);
  bad.max_steps = -1;
  const PlanAnswer refused = keeping.plan(bad);
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("max_steps"), std::string::npos) << refused.message;
}

TEST(PlannerPlan, BadExploreAwayFromIsRefused) {
  PivotPlanner p = paperPlanner();
  PlanRequest r = request(0.0, 0.52);
  r.explore_away_from = {std::numeric_limits<double>::quiet_NaN()};
  PlanAnswer a = p.plan(r);
  EXPECT_FALSE(a.success);
  EXPECT_NE(a.message.find("explore_away_from"), std::string::npos) << a.message;
  for (double outside : {-0.001, 0.0189, 0.02, 1e9}) {  // d0 = 0.0189: no contact, not a finger distance
    r.explore_away_from = {0.0171, outside};
    a = p.plan(r);
    EXPECT_FALSE(a.success) << outside;
    EXPECT_NE(a.message.find("explore_away_from entries must be finger distances in [0, d0 = 0.0189)"),
              std::string::npos)
        << a.message;
  }
  r.explore_away_from = {0.0, 0.016};  // the closed gripper is a valid "away from"
  EXPECT_TRUE(p.plan(r).success);
  r.explore_away_from = {0.0187};
  r.method = "q_learning";
  a = p.plan(r);
  EXPECT_FALSE(a.success);
  EXPECT_NE(a.message.find("dp only"), std::string::npos) << a.message;
  EXPECT_TRUE(p.plan(request(0.0, 0.52)).success);
}

TEST(PlannerPlan, StageOnesRampSlipIsModelledWhenOnAndDroppedWhenOff) {
  // xi 6 holds 0.017 N m in the closed grip (16 mm), less than the ramp's 0.028 N m (79 rad/s^2):
  // with the ramp on, the plan's prediction includes the slip (the core's simulateRelease with it),
  // and the plan differs from the one that takes the grip to hold; off, it is that plan exactly.
  const auto m = paperModel();
  const auto xi6 = FrictionParameters<double>::make(0.00568, 6.0);
  PlannerConfig c = paperConfig(21.0);
  c.mdp.stop = StopProfile::finite(1200.0, 0.25, 0.13, 0.0833).withRamp(79.0, 0.016);
  PivotPlanner with_ramp(c, m.tool, xi6);
  EXPECT_TRUE(with_ramp.rampSlip());
  PlannerConfig held = c;
  held.mdp.stop.grip_distance = 0.0;
  PivotPlanner without(held, m.tool, xi6);
  EXPECT_FALSE(without.rampSlip());
  const PlanAnswer a = with_ramp.plan(request(0.0, 0.52)), b = without.plan(request(0.0, 0.52));
  ASSERT_TRUE(a.success) << a.message;
  ASSERT_TRUE(b.success) << b.message;
  PivotModel<double> truth = m;
  truth.friction = xi6;
  EXPECT_NEAR(a.predicted_angle,
              simulateRelease(truth, 0.0, a.initial_velocity, a.finger_distance, c.mdp.stop).final_angle, 1e-9);
  EXPECT_GT(std::abs(simulateRelease(truth, 0.0, a.initial_velocity, a.finger_distance, c.mdp.stop).final_angle -
                     simulateRelease(truth, 0.0, a.initial_velocity, a.finger_distance, held.mdp.stop).final_angle),
            0.03)
      << "the slip must matter here";
  EXPECT_TRUE(a.initial_velocity != b.initial_velocity || a.finger_distance != b.finger_distance);
  with_ramp.setRampSlip(false);
  EXPECT_FALSE(with_ramp.rampSlip());
  expectSame(with_ramp.plan(request(0.0, 0.52)), b);
  with_ramp.setRampSlip(true);
  expectSame(with_ramp.plan(request(0.0, 0.52)), a);
}

TEST(PlannerPlan, AnUnreachableTargetGetsTheClosestLandingOnlyWhenAskedFor) {
  // The paper's guess (mu 0.1, xi 1) on a light tool turns it ~0.012 rad per pivot at most: in
  // this model no plan reaches 0.79 rad (every landing stays in the start's grid cell).
  ToolParameters light;
  light.inertia = 0.00002;
  light.mass = 0.015;
  light.radius = 0.05;
  PlannerConfig c = paperConfig(21.0);
  c.noise.max_contact_loss = 1.0;  // every grip may be chosen: the closest is then the farthest landing
  const auto guess = FrictionParameters<double>::make(0.1, 1.0);
  PivotPlanner p(c, light, guess);
  const PlanAnswer plain = p.plan(request(0.0, 0.79));
  EXPECT_FALSE(plain.success);
  EXPECT_NE(plain.message.find("unreachable"), std::string::npos) << plain.message;

  PivotModel<double> m;
  m.tool = light;
  m.friction = guess;
  double farthest = -1.0;
  for (double d : c.mdp.finger_distances)
    for (double v = 0.28; v <= 21.0 + 1e-9; v += 0.28) farthest = std::max(farthest, simulate(m, 0.0, v, d).final_angle);
  ASSERT_GT(farthest, 0.005);
  ASSERT_LT(farthest, 0.025);
  PlanRequest r = request(0.0, 0.79);
  r.closest_if_unreachable = true;
  for (const char* method : {"dp", "q_learning"}) {
    r.method = method;
    const PlanAnswer a = p.plan(r);
    ASSERT_TRUE(a.success) << method << ": " << a.message;
    EXPECT_EQ(a.steps_to_goal, kUnreachable) << method;
    EXPECT_EQ(a.success_probability, 0.0) << method;
    EXPECT_GT(a.initial_velocity, 20.0) << method;
    EXPECT_NEAR(a.predicted_angle, simulate(m, 0.0, a.initial_velocity, a.finger_distance).final_angle, 1e-9) << method;
    EXPECT_NEAR(a.predicted_angle, farthest, 1e-9) << method;
    EXPECT_NE(a.message.find("the closest landing instead"), std::string::npos) << a.message;
    EXPECT_NE(a.message.find("mu 0.1, xi 1"), std::string::npos) << a.message;
  }
  // The flag is part of the cached request: the plain one still fails.
  EXPECT_FALSE(p.plan(request(0.0, 0.79)).success);
  // Identification's restriction holds for the closest landing too.
  r.method = "dp";
  r.explore_away_from = {0.0187};
  const PlanAnswer probe = p.plan(r);
  ASSERT_TRUE(probe.success) << probe.message;
  EXPECT_EQ(probe.finger_distance, 0.0171);
  EXPECT_EQ(probe.steps_to_goal, kUnreachable);

  // Nothing brings the tool closer (forward-only velocities, a lower target): still a failure.
  PivotPlanner paper = paperPlanner();
  PlanRequest down = request(1.0, 0.3);
  down.closest_if_unreachable = true;
  const PlanAnswer none = paper.plan(down);
  EXPECT_FALSE(none.success);
  EXPECT_NE(none.message.find("no action brings the tool closer"), std::string::npos) << none.message;
  // A reachable target is planned as before, the flag or not.
  PlanRequest up = request(0.0, 0.52);
  up.closest_if_unreachable = true;
  expectSame(paper.plan(up), paper.plan(request(0.0, 0.52)));
}

TEST(PlannerPlan, ACurrentAngleBeyondTheGridIsPlannedFromExactly) {
  // A downward pivot that overshot the lowest state (-0.1 with this grid) leaves the tool below
  // it: the next goal is planned from there, the first step predicted exactly.
  PlannerConfig c = paperConfig();
  c.mdp.states = {-0.1, 1.75, 0.05};
  const auto m = paperModel();
  PivotPlanner p(c, m.tool, m.friction);
  for (double current : {-0.13, -0.3}) {
    PlanRequest r = request(current, 0.52);
    for (const char* method : {"dp", "q_learning"}) {
      r.method = method;
      const PlanAnswer a = p.plan(r);
      ASSERT_TRUE(a.success) << current << " " << method << ": " << a.message;
      EXPECT_GT(a.initial_velocity, 0.0);
      EXPECT_NEAR(a.predicted_angle, simulate(m, current, a.initial_velocity, a.finger_distance).final_angle, 1e-9);
      // Q-learning's steps count from the grid's edge state (its episodes start on the grid).
      if (a.steps_to_goal == 1 && std::string(method) == "dp") {
        EXPECT_NEAR(a.predicted_angle, 0.52, 0.1) << current << " " << method;
      }
    }
  }
  PlanRequest small = request(-0.13, 0.0);
  small.tolerance = 0.05;
  const PlanAnswer a = p.plan(small);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_EQ(a.steps_to_goal, 1);
  EXPECT_NEAR(a.predicted_angle, 0.0, 0.05);
}

TEST(PlannerPlan, AGuesssFirstStepLandsInsideTheGridWithNoViscousFriction) {
  // The paper's guess (mu 0.1, xi 1) is a strong viscous brake: no plan reaches 0.79 rad under it,
  // and the closest landing is a fast pivot at a wide grip. In a world with no viscous friction
  // (the MuJoCo world: mu_eff ~0, xi_eff 15.4; here the Coulomb-only model with the guess's own xi,
  // the largest landing any mu gives) that pivot leaves the grid. With the bound the first step,
  // probe or closest landing, stays inside the grid under the Coulomb-only model, and the bound is
  // tight: the next faster velocity at the chosen grip would leave it.
  const auto m = paperModel();
  PlannerConfig c = paperConfig(21.0);
  c.noise.finger_sigma = 0.0001;  // config/tool.yaml: the bound holds with the fingers 2 sd wider
  c.coulomb_bound = true;
  c.coulomb_bound_margin = 0.0;   // inside the grid itself here
  const auto guess = FrictionParameters<double>::make(0.1, 1.0);
  PivotPlanner p(c, m.tool, guess);
  EXPECT_FALSE(p.coulombBound());
  PlanRequest r = request(0.0, 0.79);
  r.closest_if_unreachable = true;
  const PlanAnswer free = p.plan(r);
  ASSERT_TRUE(free.success) << free.message;

  PivotModel<double> coulomb = m;
  coulomb.friction = FrictionParameters<double>::make(PivotPlanner::kCoulombOnlyMu, 1.0);
  const PivotMdp coulomb_mdp(c.mdp, coulomb);
  const UniformGrid states(c.mdp.states, "states");
  auto coulombLanding = [&](double v, double d) {
    return coulomb_mdp.evaluate(0.0, PivotCommand{v, d + 2.0 * c.noise.finger_sigma}).final_angle;
  };
  std::printf("free: %.2f rad/s at %.4f m, predicted %.4f, Coulomb-only %.3f rad (%s)\n", free.initial_velocity,
              free.finger_distance, free.predicted_angle, coulombLanding(free.initial_velocity, free.finger_distance),
              free.message.c_str());
  EXPECT_GT(coulombLanding(free.initial_velocity, free.finger_distance), states.max())
      << "without the bound the guess's shot leaves the grid with no viscous friction";

  p.setCoulombBound(true);
  EXPECT_TRUE(p.coulombBound());
  const UniformGrid velocities(c.mdp.velocities, "velocities");
  for (const std::vector<double>& away : {std::vector<double>{}, std::vector<double>{0.0187}, std::vector<double>{0.0183}}) {
    r.explore_away_from = away;
    const PlanAnswer a = p.plan(r);
    ASSERT_TRUE(a.success) << a.message;
    EXPECT_TRUE(a.coulomb_bounded);
    EXPECT_GT(a.initial_velocity, 0.0);
    const double landing = coulombLanding(a.initial_velocity, a.finger_distance);
    EXPECT_GE(landing, states.min()) << a.message;
    EXPECT_LE(landing, states.max()) << a.message;
    EXPECT_GT(a.predicted_angle, 0.0) << "it moves the tool under the guess too";
    std::printf("away from %zu: %.2f rad/s at %.4f m, predicted %.4f, Coulomb-only %.3f rad (%s)\n", away.size(),
                a.initial_velocity, a.finger_distance, a.predicted_angle, landing, a.message.c_str());
    // The bound is tight: the next faster velocity at the chosen grip would leave the grid.
    const double faster = a.initial_velocity + velocities.step();
    if (faster <= velocities.max() + 1e-9) {
      EXPECT_GT(coulombLanding(faster, a.finger_distance), states.max()) << "the bound is tight at " << a.finger_distance;
    }
    // In a Coulomb-only world with the MuJoCo world's xi (15.4 N) the shot turns the tool by a
    // measurable angle (the estimator's min_rotation is 0.005 rad).
    PivotModel<double> world = m;
    world.friction = FrictionParameters<double>::make(PivotPlanner::kCoulombOnlyMu, 15.4);
    EXPECT_GT(PivotMdp(c.mdp, world).evaluate(0.0, PivotCommand{a.initial_velocity, a.finger_distance}).final_angle,
              0.02);
  }
  // The widest grip, 18.7 mm: 2 finger sd wider is the tool's d0, where nothing bounds a Coulomb-only
  // travel: no first step there (the probe asking for it gets no answer, and the plain one stands).
  r.explore_away_from = {0.0171};
  const PlanAnswer widest = p.plan(r);
  EXPECT_FALSE(widest.success) << widest.finger_distance << " " << widest.initial_velocity;
  EXPECT_NE(widest.message.find("no viscous friction"), std::string::npos) << widest.message;
  // With the Coulomb-only belief's xi from the data (the estimator's xi_coulomb_only; a Coulomb
  // world of 15.4 N) the bound lets the first step go faster, still inside the grid under it.
  r.explore_away_from.clear();
  const PlanAnswer guess_bounded = p.plan(r);
  EXPECT_TRUE(guess_bounded.coulomb_bounded);
  p.setCoulombBound(true, 15.4);
  const PlanAnswer data_bounded = p.plan(r);
  ASSERT_TRUE(data_bounded.success) << data_bounded.message;
  EXPECT_TRUE(data_bounded.coulomb_bounded);
  EXPECT_GT(std::abs(data_bounded.initial_velocity), guess_bounded.initial_velocity + 1.0) << data_bounded.message;
  PivotModel<double> belief = m;
  belief.friction = FrictionParameters<double>::make(PivotPlanner::kCoulombOnlyMu, 15.4);
  const double belief_landing = PivotMdp(c.mdp, belief)
                                    .evaluate(0.0, PivotCommand{data_bounded.initial_velocity,
                                                                data_bounded.finger_distance + 2.0 * c.noise.finger_sigma})
                                    .final_angle;
  EXPECT_LE(belief_landing, states.max()) << data_bounded.message;
  // A one-shot request (max_steps 1: no attempt after it to protect) is not bounded: the free answer.
  PlanRequest one = r;
  one.max_steps = 1;
  const PlanAnswer one_bounded = p.plan(one);
  EXPECT_FALSE(one_bounded.coulomb_bounded);
  p.setCoulombBound(false);
  expectSame(p.plan(one), one_bounded);
  p.setCoulombBound(true, 15.4);
  // Off again: the free answer exactly; and the configuration can turn the bound off for good.
  p.setCoulombBound(false);
  r.explore_away_from.clear();
  expectSame(p.plan(r), free);
  EXPECT_FALSE(p.plan(r).coulomb_bounded);
  c.coulomb_bound = false;
  PivotPlanner unbounded(c, m.tool, guess);
  unbounded.setCoulombBound(true);
  EXPECT_FALSE(unbounded.coulombBound());
  expectSame(unbounded.plan(r), free);
}
