// The solvers on the paper's grid: DP against a brute-force search, Q-learning against DP, the
// paper's two targets, and the noise model's samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/testing/planner_monte_carlo.h"
#include "planner_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::testing;

namespace {
/// Fewest steps by enumerating every action sequence up to `depth`, with every transition
/// computed afresh by the dynamics core (independent of TransitionTable and of the sweeps).
int bruteForceSteps(const PivotMdp& mdp, double theta, const GoalRegion& goal, int depth) {
  if (depth == 0) return kUnreachable;
  int best = kUnreachable;
  for (std::size_t a = 0; a < mdp.actions().size(); ++a) {
    const auto r = simulate(mdp.model(), theta, mdp.actions()[a].velocity, mdp.actions()[a].finger_distance,
                            mdp.config().integration);
    const bool stopped = r.outcome == PivotOutcome::kHeld || r.outcome == PivotOutcome::kSlipsBack;
    const int next = stopped ? mdp.states().nearest(r.final_angle) : -1;
    if (next < 0) continue;
    if (goal.contains(r.final_angle)) return 1;
    const int rest = bruteForceSteps(mdp, mdp.states().value(next), goal, depth - 1);
    if (rest != kUnreachable && (best == kUnreachable || rest + 1 < best)) best = rest + 1;
  }
  return best;
}

MdpConfig smallGrid() {
  MdpConfig c;
  c.states = {0.0, 1.0, 0.2};        // 6 states
  c.velocities = {1.0, 6.0, 2.5};    // 3 velocities
  c.finger_distances = {0.0171, 0.0183};
  c.tolerance = 0.05;
  return c;
}
}  // namespace

TEST(PlannerSolvers, DpStepsEqualBruteForceOnSmallGrids) {
  int multi_step = 0, unreachable = 0;
  MdpConfig both_ways = smallGrid();
  both_ways.velocities = {-4.0, 4.0, 8.0};  // -4 and 4 rad/s: the tool may turn back
  for (const MdpConfig& config : {smallGrid(), both_ways})
  for (double g : {0.0, -9.81, 5.0}) {
    const PivotMdp mdp(config, paperModel(g));
    const TransitionTable table(mdp);
    for (double target : {0.2, 0.6, 1.0, 0.0}) {
      const GoalRegion goal{target, 0.05};
      const StepsToGoal dp = solveShortestPath(table, goal);
      for (std::size_t s = 0; s < table.states(); ++s) {
        const int brute = bruteForceSteps(mdp, mdp.states().value(s), goal, 6);
        EXPECT_EQ(dp.steps[s], brute) << "g " << g << " target " << target << " state " << s << " v_min "
                                      << config.velocities.min;
        multi_step += brute > 1;
        unreachable += brute == kUnreachable;
      }
    }
  }
  // The comparison covers all three kinds of answer.
  EXPECT_GT(multi_step, 0);
  EXPECT_GT(unreachable, 0);
}

// The shortest path over a subset of the actions: never shorter than over all of them, equal when
// the subset is all, and unreachable with none; a mask of the wrong size is refused.
TEST(PlannerSolvers, ShortestPathOverUsableActions) {
  const auto model = paperModel();
  const PlannerConfig config = paperConfig(21.0);
  const PivotMdp mdp(config.mdp, model);
  const TransitionTable table(mdp);
  const GoalRegion goal{0.85, 0.1};
  const StepsToGoal all = solveShortestPath(table, goal);
  std::vector<bool> firm(table.actions()), every(table.actions(), true), none(table.actions(), false);
  for (std::size_t a = 0; a < table.actions(); ++a) firm[a] = mdp.actions()[a].finger_distance < 0.0185;
  const StepsToGoal restricted = solveShortestPath(table, goal, firm);
  EXPECT_EQ(solveShortestPath(table, goal, every).steps, all.steps);
  int longer = 0;
  for (std::size_t s = 0; s < table.states(); ++s) {
    if (all.steps[s] == kUnreachable) {
      EXPECT_EQ(restricted.steps[s], kUnreachable);
      continue;
    }
    if (restricted.steps[s] == kUnreachable) continue;
    EXPECT_GE(restricted.steps[s], all.steps[s]) << s;
    longer += restricted.steps[s] > all.steps[s];
  }
  EXPECT_GT(longer, 0);  // 0 -> 0.85 among them: one step only at 18.7 mm (0.77; 18.3 mm: 0.69)
  EXPECT_EQ(all.steps[0], 1);
  EXPECT_EQ(restricted.steps[0], 2);
  for (int k : solveShortestPath(table, goal, none).steps) EXPECT_EQ(k, kUnreachable);
  EXPECT_THROW(solveShortestPath(table, goal, std::vector<bool>(3, true)), std::invalid_argument);
}

TEST(PlannerSolvers, BothMethodsReachPaperTarget052InOneStep) {
  const auto model = paperModel();
  PivotPlanner planner(paperConfig(15.0), model.tool, model.friction);
  double dp_probability = 0.0;
  for (const char* method : {"dp", "q_learning"}) {
    PlanRequest r;
    r.current_angle = 0.0;
    r.target_angle = 0.52;
    r.method = method;
    const PlanAnswer a = planner.plan(r);
    ASSERT_TRUE(a.success) << method << ": " << a.message;
    EXPECT_EQ(a.steps_to_goal, 1) << method;
    const double outcome = simulatedFinalAngle(model, 0.0, a.initial_velocity, a.finger_distance);
    EXPECT_NEAR(outcome, 0.52, 0.1) << method;
    EXPECT_NEAR(a.predicted_angle, outcome, 1e-9) << method;
    EXPECT_GT(a.success_probability, 0.0) << method;
    // DP picks the most robust one-step action; Q-learning any one-step action.
    if (std::string(method) == "dp") {
      dp_probability = a.success_probability;
    } else {
      EXPECT_LE(a.success_probability, dp_probability);
    }
  }
}

TEST(PlannerSolvers, Target079IsOneStepAtVmax21AndMoreAtVmax15) {
  const auto model = paperModel();
  PlanRequest r;
  r.current_angle = 0.0;
  r.target_angle = 0.79;
  PivotPlanner p21(paperConfig(21.0), model.tool, model.friction);
  const PlanAnswer a21 = p21.plan(r);
  ASSERT_TRUE(a21.success) << a21.message;
  EXPECT_EQ(a21.steps_to_goal, 1);
  EXPECT_NEAR(simulatedFinalAngle(model, 0.0, a21.initial_velocity, a21.finger_distance), 0.79, 0.1);

  PivotPlanner p15(paperConfig(15.0), model.tool, model.friction);
  const PlanAnswer a15 = p15.plan(r);
  ASSERT_TRUE(a15.success) << a15.message;
  EXPECT_GT(a15.steps_to_goal, 1);
  EXPECT_NE(a15.message.find("steps"), std::string::npos) << a15.message;
  // The first step must leave the tool where the remaining plan starts: re-plan from there.
  r.current_angle = a15.predicted_angle;
  const PlanAnswer second = p15.plan(r);
  ASSERT_TRUE(second.success) << second.message;
  EXPECT_EQ(second.steps_to_goal, a15.steps_to_goal - 1);
}

TEST(PlannerSolvers, QLearningTrainedLongEnoughMatchesDpStepsOnPaperGrid) {
  const auto model = paperModel();
  const PivotMdp mdp(paperConfig(15.0).mdp, model);
  const TransitionTable table(mdp);
  for (double target : {0.52, 0.79, 1.2}) {
    const GoalRegion goal{target, 0.1};
    const int dp = solveShortestPath(table, goal).steps[0];
    ASSERT_NE(dp, kUnreachable);
    QLearningConfig q;
    QLearner learner(table, goal, 0, q);
    for (int e = 0; e < 3000; ++e) learner.runEpisode();
    EXPECT_EQ(learner.greedySteps(0), dp) << "target " << target;
    EXPECT_EQ(learner.actionsTaken(), 3000L * q.iterations_per_episode);
    EXPECT_NEAR(learner.epsilon(), 0.3 * std::pow(0.9999, 3000.0 * 50), 1e-12);
  }
}

TEST(PlannerSolvers, QLearningIsReproducibleForASeed) {
  const PivotMdp mdp(paperConfig(15.0).mdp, paperModel());
  const TransitionTable table(mdp);
  const GoalRegion goal{0.79, 0.1};
  QLearningConfig c;
  QLearner a(table, goal, 0, c), b(table, goal, 0, c);
  c.seed = 7;
  QLearner other(table, goal, 0, c);
  for (int e = 0; e < 200; ++e) {
    a.runEpisode();
    b.runEpisode();
    other.runEpisode();
  }
  bool differs = false;
  for (std::size_t s = 0; s < table.states(); ++s)
    for (std::size_t act = 0; act < table.actions(); ++act) {
      ASSERT_EQ(a.q(s, act), b.q(s, act));
      differs = differs || a.q(s, act) != other.q(s, act);
    }
  EXPECT_TRUE(differs) << "the seed has no effect";
}

TEST(PlannerSolvers, QLearningUntrainedGreedyTiesToLowestAction) {
  const PivotMdp mdp(paperConfig(15.0).mdp, paperModel());
  const TransitionTable table(mdp);
  QLearningConfig c;
  c.initial_value = 0.25;
  QLearner learner(table, GoalRegion{0.52, 0.1}, 0, c);
  EXPECT_EQ(learner.greedyAction(0), 0u);
  EXPECT_EQ(learner.q(3, 17), 0.25);
  // Action 0 does not move the tool: the untrained greedy policy loops, never reaches the goal.
  EXPECT_EQ(learner.greedySteps(0), kUnreachable);
  EXPECT_GE(learner.trainUntilGreedyReaches(5000), 1);
  EXPECT_NE(learner.greedySteps(0), kUnreachable);
}

TEST(PlannerSolvers, TheNoiseIsEvaluatedAtTheGaussHermiteNodes) {
  NoiseConfig c;
  c.velocity_sigma = 0.07;
  c.finger_sigma = 0.0005;
  c.samples = 5;
  const NoiseModel n(c);
  // The 5-point rule of the probabilists' Hermite polynomials: 0, +-sqrt(5 -+ sqrt(10)).
  const std::vector<double> expected{-std::sqrt(5 + std::sqrt(10.0)), -std::sqrt(5 - std::sqrt(10.0)), 0.0,
                                     std::sqrt(5 - std::sqrt(10.0)), std::sqrt(5 + std::sqrt(10.0))};
  for (const auto* nodes : {&n.velocityNodes(), &n.fingerNodes()}) {
    ASSERT_EQ(nodes->size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR((*nodes)[i], expected[i], 1e-12) << i;
  }
  EXPECT_EQ(n.velocitySigma(), 0.07);
  EXPECT_EQ(n.fingerSigma(), 0.0005);
  c.velocity_sigma = 0.0;
  c.finger_sigma = 0.0;
  const NoiseModel exact(c);
  EXPECT_EQ(exact.velocityNodes(), std::vector<double>{0.0});
  EXPECT_EQ(exact.fingerNodes(), std::vector<double>{0.0});
}

TEST(PlannerSolvers, NormalCdf) {
  EXPECT_NEAR(normalCdf(0.0), 0.5, 1e-15);
  EXPECT_NEAR(normalCdf(1.959963984540054), 0.975, 1e-12);
  EXPECT_NEAR(normalCdf(-2.0), 0.0227501319481792, 1e-14);
}

TEST(PlannerSolvers, TheLossOfContactIsCountedExactly) {
  NoiseConfig c;
  c.finger_sigma = 0.0001;
  const NoiseModel n(c);
  // d = 18.7 mm, d0 = 18.9 mm: 2 sigma from first contact, P(Z >= 2) = 2.275 %. (The 5-node
  // Gauss-Hermite rule counted 1.13 %: only its node at 2.86 sigma lost the tool.)
  EXPECT_NEAR(n.contactLoss(0.0002), 0.0227501319, 1e-9);
  EXPECT_NEAR(n.contactLoss(0.0), 0.5, 1e-15);
  EXPECT_NEAR(n.contactLoss(-0.0001), 0.8413447461, 1e-9);  // already past d0: likelier lost than not
  c.finger_sigma = 0.0;
  const NoiseModel exact(c);
  EXPECT_EQ(exact.contactLoss(0.0002), 0.0);
  EXPECT_EQ(exact.contactLoss(0.0), 1.0);
}

// With the fingers exact, success is alpha inside the band whose pivots land in the goal; the
// landing angle grows with alpha, so the band's edges are found by bisection on the model, and
// P = Phi(z_hi) - Phi(z_lo) exactly. The interpolated integration must agree; the former 5-node
// sum could only return sums of its weights (0.011, 0.222, 0.533, ...).
TEST(PlannerSolvers, SuccessAlongTheVelocityNoiseIsIntegratedExactly) {
  const auto model = paperModel();
  PlannerConfig config = paperConfig(15.0);
  config.noise.finger_sigma = 0.0;
  config.noise.velocity_sigma = 0.05;
  const PivotMdp mdp(config.mdp, model);
  const TransitionTable table(mdp);
  const NoiseModel noise(config.noise);
  const StepsToGoal steps = solveShortestPath(table, GoalRegion{0.52, 0.1});
  int checked = 0;
  for (const double target : {0.35, 0.52, 0.79}) {
    for (const double tolerance : {0.02, 0.05, 0.1}) {
      const GoalRegion goal{target, tolerance};
      for (const double d : config.mdp.finger_distances) {
        for (const double v : {6.0, 10.0, 15.0}) {
          const PivotCommand a{v, d};
          auto angle = [&](double z) { return mdp.evaluate(0.0, {v * (1.0 + 0.05 * z), d}).final_angle; };
          // z where the landing angle crosses `edge` (angle(z) increasing), clamped to +-8.
          auto crossing = [&](double edge) {
            double lo = -8.0, hi = 8.0;
            if (!(angle(lo) < edge)) return lo;
            if (!(angle(hi) > edge)) return hi;
            for (int k = 0; k < 60; ++k) {
              const double mid = 0.5 * (lo + hi);
              (angle(mid) < edge ? lo : hi) = mid;
            }
            return 0.5 * (lo + hi);
          };
          const double exact = normalCdf(crossing(target + tolerance)) - normalCdf(crossing(target - tolerance));
          const double p = successProbability(mdp, 0.0, a, goal, 1, steps, noise);
          EXPECT_NEAR(p, exact, 0.01) << "target " << target << " tol " << tolerance << " d " << d << " v " << v;
          if (exact > 0.05 && exact < 0.95) ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10);  // enough cases with a partial band to matter
}

// The predicted success and loss-of-contact rates against Monte Carlo draws of the same noise
// model, per action class (one per finger distance, the velocity closest to the goal), at the
// gripper's repeatability (0.1 mm) and the paper's accuracy (0.5 mm): both within the sampling
// error (the success rate plus 0.01 for the interpolation between the nodes).
TEST(PlannerSolvers, PredictedRatesMatchMonteCarloPerActionClass) {
  const auto model = paperModel();
  for (const double sigma : {0.0001, 0.0005}) {
    PlannerConfig config = paperConfig(15.0);
    config.noise.finger_sigma = sigma;
    const int n = 20000;
    const std::vector<ActionClassRates> rates = oneStepRatesPerFingerDistance(config, model, GoalRegion{0.52, 0.1}, n, 7);
    ASSERT_EQ(rates.size(), config.mdp.finger_distances.size());
    for (const ActionClassRates& r : rates) {
      const double d = r.action.finger_distance, predicted = r.predicted, predicted_loss = r.predicted_loss;
      const PivotCommand& best = r.action;
      const int within = r.counts.within, lost = r.counts.lost;
      const double measured = static_cast<double>(within) / n, measured_loss = static_cast<double>(lost) / n;
      const double se = std::sqrt(std::max(predicted * (1 - predicted), 1e-4) / n);
      const double se_loss = std::sqrt(std::max(predicted_loss * (1 - predicted_loss), 1e-4) / n);
      std::printf("sigma %.1f mm, d %.4f m, v %.1f rad/s: within-delta predicted %.4f measured %.4f; "
                  "lost contact predicted %.4f measured %.4f\n",
                  sigma * 1e3, d, best.velocity, predicted, measured, predicted_loss, measured_loss);
      EXPECT_NEAR(measured_loss, predicted_loss, 4.0 * se_loss) << "sigma " << sigma << " d " << d;
      // A lost tool never succeeds: the success probability cannot exceed the chance of keeping it
      // (the 5-node rule said 0.986 at d = 18.7 mm, sigma 0.1 mm, where 2.3 % lose the tool).
      EXPECT_LE(predicted, 1.0 - measured_loss + 4.0 * se_loss) << "sigma " << sigma << " d " << d;
      // Within the sampling error and the interpolation's own (a 5-node Gauss-Hermite sum of the
      // indicator was up to 0.13 off here).
      EXPECT_NEAR(measured, predicted, 4.0 * se + 0.01) << "sigma " << sigma << " d " << d;
    }
  }
}

// The DP's choice among equally short actions is the one most likely to succeed (one step: land
// in the goal; two steps: land where one more step suffices), whatever the early exits skip.
TEST(PlannerSolvers, DpPicksTheMostRobustOfTheShortestActions) {
  const auto model = paperModel();
  const PlannerConfig config = paperConfig(15.0);
  PivotPlanner planner(config, model.tool, model.friction);
  const PivotMdp mdp(config.mdp, model);
  const TransitionTable table(mdp);
  const NoiseModel noise(config.noise);
  for (const double target : {0.52, 0.79}) {
    PlanRequest r;
    r.current_angle = 0.0;
    r.target_angle = target;
    const PlanAnswer a = planner.plan(r);
    ASSERT_TRUE(a.success);
    const GoalRegion goal{target, 0.1};
    const StepsToGoal steps = solveShortestPath(table, goal);
    const int budget = steps.steps[0];
    EXPECT_EQ(a.steps_to_goal, budget);
    int candidates = 0;
    double best_p = 0.0, lowest_p = 1.0;
    for (std::size_t act = 0; act < table.actions(); ++act) {
      if (steps.via(table.at(0, act), goal) != budget) continue;
      ++candidates;
      const double p = successProbability(mdp, 0.0, mdp.actions()[act], goal, budget, steps, noise);
      best_p = std::max(best_p, p);
      lowest_p = std::min(lowest_p, p);
    }
    EXPECT_GT(candidates, 10) << target;
    EXPECT_NEAR(a.success_probability, best_p, 1e-12) << target;
    EXPECT_LT(lowest_p, best_p) << target;  // the choice matters
    std::printf("target %.2f: %d candidates of %d steps, chosen p = %.3f, worst candidate p = %.3f\n", target,
                candidates, budget, best_p, lowest_p);
  }
}
