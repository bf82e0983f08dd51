// Benchmark: the planner's predicted rates against Monte Carlo draws, per action class. For each
// finger distance of the paper's grid, the one-step action whose prediction lands closest to
// 0.52 rad from theta0 = 0; for finger errors of 0.1 mm (the gripper's repeatability) and 0.5 mm
// (the paper's accuracy), the predicted probability of ending within delta and of losing the tool
// (d + error >= d0) against the rates over N draws of (alpha, finger error) through the dynamics
// core. This checks the planner's quadrature against its own noise model (it is not a test of
// the simulator's physics); the former 5-node Gauss-Hermite count of the loss is shown beside it
// (the planner now counts the loss exactly, and integrates the landing angle between its nodes).
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "baxter_pivoting/planner/pivot_mdp.h"
#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/testing/planner_monte_carlo.h"

using namespace baxter_pivoting;

namespace {
/// What the 5-node Gauss-Hermite rule in the finger error counted as lost before.
double gaussHermite5Loss(double margin, double sigma) {
  const double nodes[] = {-2.856970013872806, -1.355626179974266, 0.0, 1.355626179974266, 2.856970013872806};
  const double weights[] = {0.011257411327721, 0.222075922005613, 0.533333333333333, 0.222075922005613,
                            0.011257411327721};
  double lost = 0.0;
  for (int i = 0; i < 5; ++i)
    if (sigma * nodes[i] >= margin) lost += weights[i];
  return lost;
}
}  // namespace

int main() {
  const int draws = 2000;
  PivotModel<double> model;  // the paper's tool and friction
  std::printf("## Planner: predicted vs measured within-delta and lost-contact rates\n\n"
              "Per action class (one-step action to 0.52 rad from theta0 = 0 at each finger distance, delta 0.1 rad, "
              "paper tool and friction, velocity error sd 5 %%), the planner's success probability and its exact "
              "P(d + error >= d0) against the rates over %d Monte Carlo draws of its own noise model through the "
              "dynamics core (binomial sd in brackets). \"GH-5 lost\" is what the former 5-node Gauss-Hermite rule "
              "counted as a loss of contact.\n\n",
              draws);
  std::printf("| finger sd (mm) | d (mm) | theta_dot_0 (rad/s) | within delta: predicted | measured | lost contact: "
              "predicted | measured | GH-5 lost |\n|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const double sigma : {0.0001, 0.0005}) {
    PlannerConfig config;
    config.mdp.velocities = {0.0, 15.0, 0.2};
    config.noise.finger_sigma = sigma;
    for (const testing::ActionClassRates& r :
         testing::oneStepRatesPerFingerDistance(config, model, GoalRegion{0.52, 0.1}, draws, 11)) {
      const double d = r.action.finger_distance, p = r.predicted, loss = r.predicted_loss;
      const PivotCommand& best = r.action;
      const double pw = static_cast<double>(r.counts.within) / draws, pl = static_cast<double>(r.counts.lost) / draws;
      std::printf("| %.1f | %.1f | %.1f | %.3f | %.3f (%.3f) | %.4f | %.4f (%.4f) | %.4f |\n", sigma * 1e3, d * 1e3,
                  best.velocity, p, pw, std::sqrt(pw * (1 - pw) / draws), loss, pl, std::sqrt(pl * (1 - pl) / draws),
                  gaussHermite5Loss(model.tool.d0 - d, sigma));
    }
  }
  std::printf("\n");
  return 0;
}
