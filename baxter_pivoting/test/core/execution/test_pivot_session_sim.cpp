// Algorithm 1 end to end without ROS: the core PivotSession runs the paper's Fig. 9 case (0.79 rad
// from the wrong guess mu 0.1, xi 1, then back to 0.05) against the core SimWorld on a simulated
// clock, with the core's stages 1-3, planner and estimator (testing/session_sim_world.h). The world's
// friction is its own (config/sim.yaml's truth); only what the session measures reaches the estimator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "baxter_pivoting/testing/session_sim_world.h"

using namespace baxter_pivoting;
using sim_session::SimSessionWorld;
using sim_session::WorldSpec;

namespace {

SessionOutcome runGoal(PivotSession& session, double target, unsigned max_attempts) {
  SessionGoal goal;
  goal.goal = resolveGoal(PivotGoalRequest{target, 0.1, max_attempts, ""}, PivotGoalLimits{}, 0.1, 8);
  EXPECT_TRUE(goal.goal.valid) << goal.goal.reason;
  session.begin(goal);
  return session.run();
}

std::size_t countStage(const std::vector<std::pair<double, PivotStage>>& stages, PivotStage stage) {
  return static_cast<std::size_t>(
      std::count_if(stages.begin(), stages.end(), [stage](const auto& s) { return s.second == stage; }));
}

}  // namespace

class PivotSessionSim : public ::testing::TestWithParam<unsigned> {};

TEST_P(PivotSessionSim, Fig9FromTheWrongGuessThenBack) {
  WorldSpec spec;
  spec.seed = GetParam();  // the world's finger and velocity errors, the tag's noise
  SimSessionWorld world(spec);
  PivotSession session(world, world.sessionSettings());
  world.attach(session);

  const SessionOutcome up = runGoal(session, 0.79, 10);
  ASSERT_EQ(up.end, SessionOutcome::kSucceeded) << up.message;
  EXPECT_NEAR(world.trueAngle(), 0.79, 0.1 + 0.01) << up.message;
  EXPECT_GE(up.attempts.size(), 1u);
  EXPECT_LE(up.attempts.size(), 8u) << up.message;  // the paper's Fig. 9 needed 8
  // Every attempt ran stages 1-3 on the arm, and each was observed and handed to the estimator.
  EXPECT_EQ(countStage(world.stageTimes, PivotStage::kAccelerating), up.attempts.size());
  EXPECT_EQ(countStage(world.stageTimes, PivotStage::kRotating), up.attempts.size());
  EXPECT_EQ(world.estimator().observations().size(), up.attempts.size());
  const FrictionFit after_up = world.estimator().estimate();
  // The guess is 18 times the world's mu: the estimate has moved most of the way to the truth.
  EXPECT_LT(std::abs(std::log(after_up.mu / spec.true_mu)), std::log(2.0)) << after_up.message;

  world.stageTimes.clear();
  const SessionOutcome down = runGoal(session, 0.05, 10);
  ASSERT_EQ(down.end, SessionOutcome::kSucceeded) << down.message;
  EXPECT_NEAR(world.trueAngle(), 0.05, 0.1 + 0.01) << down.message;
  EXPECT_LE(down.attempts.size(), 3u) << down.message;
  for (const AttemptEntry& a : down.attempts) EXPECT_LT(a.initial_velocity, 0.0) << "a downward pivot";
  const FrictionFit after_down = world.estimator().estimate();
  EXPECT_LT(std::abs(std::log(after_down.mu / spec.true_mu)), std::log(1.5)) << after_down.message;
  EXPECT_LT(std::abs(std::log(after_down.xi / spec.true_xi)), std::log(1.5)) << after_down.message;
  std::printf("Fig. 9 on the core SimWorld: up %zu attempts, down %zu; mu %.5f xi %.3f (world %.5f %.3f); %.1f s "
              "simulated\n", up.attempts.size(), down.attempts.size(), after_down.mu, after_down.xi, spec.true_mu,
              spec.true_xi, world.time());
}

INSTANTIATE_TEST_SUITE_P(Seeds, PivotSessionSim, ::testing::Values(1u, 2u, 3u));

// The measured grasp: a world gripped 2 cm further out than configured, and a tool 0.3 mm thicker.
// The session measures r from the tag and d0 from where the gripper's force rises, plans and
// drives with them, and every observation carries them, so the friction comes out as the world's
// (without the measurement, mu and xi absorb the grasp: about -25 % for r + 2 cm).
struct GraspWorld {
  double dr, dd0;
};
class PivotSessionSimGrasp : public ::testing::TestWithParam<GraspWorld> {};

TEST_P(PivotSessionSimGrasp, TheMeasuredGraspKeepsTheFrictionTheContacts) {
  WorldSpec spec;
  spec.seed = 2;
  spec.world_radius = 0.084 + GetParam().dr;
  spec.world_d0 = 0.0189 + GetParam().dd0;
  SimSessionWorld world(spec);
  PivotSession session(world, world.sessionSettings());
  world.attach(session);
  // d0 needs the more rests: each attempt gives two (the release, the firm grip), and the firm
  // grips all sit at one commanded position, so the releases tell where the force rises: at the
  // believed 0.1 mm finger error per go about 0.07 mm after five, closer with the longer chain.
  const std::vector<double> targets = GetParam().dd0 != 0.0 ? std::vector<double>{0.79, 0.05, 0.52, 1.0, 0.3, 0.9, 0.1}
                                                            : std::vector<double>{0.79, 0.05, 0.52};
  for (const double target : targets) {
    const SessionOutcome out = runGoal(session, target, 10);
    ASSERT_EQ(out.end, SessionOutcome::kSucceeded) << target << ": " << out.message;
  }
  const GraspState& g = session.grasp();
  EXPECT_NEAR(g.radius, spec.world_radius, 0.003) << g.message;
  EXPECT_EQ(g.radius_measured, GetParam().dr != 0.0) << g.message;
  if (GetParam().dd0 != 0.0) {
    EXPECT_TRUE(g.d0_measured) << g.message;
    EXPECT_NEAR(g.d0, spec.world_d0, 0.0001) << g.message;
  }
  for (const FrictionObservation& o : world.estimator().observations()) EXPECT_GT(o.grasp_radius, 0.0);
  const FrictionFit fit = world.estimator().estimate();
  EXPECT_LT(std::abs(fit.mu / spec.true_mu - 1.0), 0.2) << fit.message;
  EXPECT_LT(std::abs(fit.xi / spec.true_xi - 1.0), 0.2) << fit.message;
  std::printf("grasp r %+.3f d0 %+.4f: r %.4f (%s) d0 %.5f (%s); mu %.5f xi %.3f\n", GetParam().dr, GetParam().dd0,
              g.radius, g.radius_measured ? "measured" : "configured", g.d0, g.d0_measured ? "measured" : "configured",
              fit.mu, fit.xi);
}

INSTANTIATE_TEST_SUITE_P(Worlds, PivotSessionSimGrasp,
                         ::testing::Values(GraspWorld{0.02, 0.0}, GraspWorld{-0.02, 0.0}, GraspWorld{0.0, 0.0003}));
