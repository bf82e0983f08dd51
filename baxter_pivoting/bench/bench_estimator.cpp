// Benchmark of the friction estimator: solve time and iterations from the paper's wrong start
// (mu 0.1, xi 1) for N observations, and attempts to reach the goal in a simulated Algorithm 1
// loop. Prints Markdown for bench/RESULTS.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "baxter_pivoting/testing/paper_action_grid.h"
#include "baxter_pivoting/testing/session_sim_world.h"
#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/estimator/friction_estimator.h"

using namespace baxter_pivoting;

namespace {
constexpr double kTrueMu = 0.00568, kTrueXi = 11.976, kWrongMu = 0.1, kWrongXi = 1.0, kNoise = 0.02;

/// N observations of random grid actions (true friction + 0.02 rad noise), under `gravity`.
std::vector<FrictionObservation> randomObservations(int n, unsigned seed, const InPlaneGravity& gravity) {
  std::mt19937 rng(seed);
  const auto grid = estimator_sim::paperActionGrid();
  std::uniform_int_distribution<std::size_t> pick(0, grid.size() - 1);
  std::normal_distribution<double> noise(0.0, kNoise);
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, gravity);
  std::vector<FrictionObservation> obs;
  while (static_cast<int>(obs.size()) < n) {
    const auto a = grid[pick(rng)];
    FrictionObservation o;
    o.initial_velocity = a.velocity;
    o.finger_distance = a.distance;
    o.gravity = gravity;
    o.observed_angle = simulate(truth, 0.0, a.velocity, a.distance).final_angle + noise(rng);
    if (o.observed_angle > 0.05) obs.push_back(o);  // the estimator would reject "did not move"
  }
  return obs;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void solveTable(const char* title, const InPlaneGravity& gravity, LossType loss) {
  std::printf("\n### %s\n\n", title);
  std::printf("| N | median solve ms | max solve ms | median iterations | median mu error | median xi error | converged |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  FrictionEstimatorConfig config;
  config.prior_mu = kWrongMu;
  config.prior_xi = kWrongXi;
  config.loss = loss;
  for (int n : {1, 8, 50, 200}) {
    std::vector<double> ms, iterations, mu_err, xi_err;
    int converged = 0;
    const int repeats = 10;
    for (int r = 0; r < repeats; ++r) {
      const auto obs = randomObservations(n, 100 + r, gravity);
      const auto t0 = std::chrono::steady_clock::now();
      const auto fit = fitFriction(obs, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      iterations.push_back(fit.iterations);
      mu_err.push_back(std::abs(fit.mu - kTrueMu) / kTrueMu);
      xi_err.push_back(std::abs(fit.xi - kTrueXi) / kTrueXi);
      converged += fit.converged;
    }
    std::printf("| %d | %.2f | %.2f | %.0f | %.1f %% | %.1f %% | %d/%d |\n", n, median(ms),
                *std::max_element(ms.begin(), ms.end()), median(iterations), 100 * median(mu_err),
                100 * median(xi_err), converged, repeats);
  }
}

void attemptsTable() {
  constexpr unsigned kSeeds = 20;
  std::printf("\n### Attempts to reach the goal (Algorithm 1: the core PivotSession on the core SimWorld, %u seeds)\n\n",
              kSeeds);
  std::printf("From the paper's wrong guess mu 0.1, xi 1 (prior and first estimate) in a world of mu 0.00568, "
              "xi 11.976; the tool at 0 rad, delta 0.1 rad, at most 10 attempts. Stages 1-3, the planner (dp) and "
              "the estimator are the core's, as the nodes run them (testing/session_sim_world.h); the seed varies "
              "the world's finger and arm velocity errors and the tag's noise. Paper (pySMAC, 0.79 rad): 8 "
              "attempts.\n\n");
  std::printf("| goal rad | median attempts | max attempts | reached | median mu error | median xi error |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<std::string> misses;
  for (const double goal : {0.79, 0.52, 0.35}) {
    std::vector<double> attempts, mu_err, xi_err;
    unsigned reached = 0;
    for (unsigned seed = 1; seed <= kSeeds; ++seed) {
      sim_session::WorldSpec spec;
      spec.seed = seed;
      sim_session::SimSessionWorld world(spec);
      PivotSession session(world, world.sessionSettings());
      world.attach(session);
      SessionGoal g;
      g.goal = resolveGoal(PivotGoalRequest{goal, 0.1, 10, ""}, PivotGoalLimits{}, 0.1, 8);
      session.begin(g);
      const SessionOutcome out = session.run();
      attempts.push_back(static_cast<double>(out.attempts.size()));
      const bool hit = out.end == SessionOutcome::kSucceeded && std::abs(world.trueAngle() - goal) <= 0.1;
      reached += hit;
      if (!hit)
        misses.push_back("goal " + formatShort(goal) + ", seed " + std::to_string(seed) + ": true angle " +
                         formatShort(world.trueAngle()) + "; " + out.message);
      const FrictionFit& fit = world.estimator().estimate();
      mu_err.push_back(std::abs(fit.mu - spec.true_mu) / spec.true_mu);
      xi_err.push_back(std::abs(fit.xi - spec.true_xi) / spec.true_xi);
    }
    std::printf("| %.2f | %.1f | %.0f | %u/%u | %.0f %% | %.0f %% |\n", goal, median(attempts),
                *std::max_element(attempts.begin(), attempts.end()), reached, kSeeds, 100 * median(mu_err),
                100 * median(xi_err));
  }
  if (!misses.empty()) std::printf("\nThe runs that missed:\n");
  for (const std::string& m : misses) std::printf("- %s\n", m.c_str());
}
}  // namespace

int main() {
  std::printf("## Friction estimator (Ceres fit of mu, xi)\n\n");
  std::printf("One fit (fitFriction: two-stage robust solve, covariance, identifiability check) of N "
              "observations of random actions from the paper's grid, from the paper's wrong start mu 0.1, "
              "xi 1 (also the prior), truth mu 0.00568, xi 11.976, 0.02 rad noise; 10 data sets per N, one "
              "core. Iterations are Ceres iterations summed over both stages.\n");
  solveTable("Horizontal plane (closed form, Cauchy loss)", {}, LossType::kCauchy);
  solveTable("Horizontal plane (closed form, no robust loss)", {}, LossType::kNone);
  solveTable("Vertical plane g_p = -9.81 (RK4 integrator with Jets, Cauchy loss)", {-9.81, 0.0}, LossType::kCauchy);
  attemptsTable();
  return 0;
}
