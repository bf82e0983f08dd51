// The grasp, measured: the chain 0.79 -> 0.05 -> 0.52 in one attempt -> 1.0 from the paper's guess
// (mu 0.1, xi 1) in worlds whose grasp is not the configured one, with the grasp measured (r from
// the tag, d0 from the gripper's force) and without. The session, stages 1-3, planner and estimator
// are the core's as the nodes run them (testing/session_sim_world.h); the seed varies the world's
// finger and velocity errors, the tag's noise and the camera's calibration error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "baxter_pivoting/testing/session_sim_world.h"

using namespace baxter_pivoting;

namespace {
constexpr unsigned kSeeds = 10;

struct World {
  const char* name;
  double dr, dd0, finger_sigma;
  double regrasp = 0.0;  ///< m, /pivot/sim/regrasp after the first goal
  bool believed = false;  ///< the configuration says the world's r (the model's own limit there)
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

SessionOutcome runGoal(PivotSession& session, double target, unsigned attempts) {
  SessionGoal g;
  g.goal = resolveGoal(PivotGoalRequest{target, 0.1, attempts, ""}, PivotGoalLimits{}, 0.1, 8);
  session.begin(g);
  return session.run();
}

void row(const World& w, bool measure) {
  unsigned chains = 0, one_shot = 0, within = 0, xi_covered = 0, r_ok = 0, d0_ok = 0;
  std::vector<double> r_err, d0_err, mu_err, xi_err;
  std::vector<double> per_goal[4];
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    sim_session::WorldSpec spec;
    spec.seed = seed;
    spec.world_radius = 0.084 + w.dr;  // before a regrasp
    spec.world_d0 = 0.0189 + w.dd0;
    const double truth_d0 = spec.world_d0;
    spec.finger_sigma = w.finger_sigma;
    spec.measure_grasp = measure;
    if (w.believed) spec.belief_radius = spec.world_radius;
    if (std::getenv("PIVOT_BENCH_NOISE_FREE")) {  // the model's own bias, without the world's noise
      spec.finger_sigma = 0.0;
      spec.velocity_error_sigma = 0.0;
      spec.tag_sigma = 0.0005;
    }
    sim_session::SimSessionWorld world(spec);
    PivotSession session(world, world.sessionSettings());
    world.attach(session);
    bool ok = true;
    const double targets[] = {0.79, 0.05, 0.52, 1.0};
    const unsigned limits[] = {10, 10, 1, 10};
    for (int i = 0; i < 4; ++i) {
      if (i == 1 && w.regrasp != 0.0 && !world.regrasp(w.regrasp).success) ok = false;
      const SessionOutcome out = runGoal(session, targets[i], limits[i]);
      per_goal[i].push_back(static_cast<double>(out.attempts.size()));
      // Reached as the e2e tests judge it: the session's own measurement said so, and the true angle
      // lies within the tolerance plus the tag's noise (3 sigma).
      const bool hit = out.end == SessionOutcome::kSucceeded && std::abs(world.trueAngle() - targets[i]) <= 0.1 + 0.01;
      if (i == 2 && hit) ++one_shot;
      if (!hit && std::getenv("PIVOT_BENCH_VERBOSE"))
        std::fprintf(stderr, "%s seed %u: goal %.2f missed: %s\n", w.name, seed, targets[i], out.message.c_str());
      ok = ok && (hit || i == 2);  // the one-shot goal may miss; every goal runs from where the last landed
    }
    chains += ok;
    const GraspState& g = session.grasp();
    if (std::getenv("PIVOT_BENCH_VERBOSE")) {
      unsigned changes = 0;  // how often the r in use changed: each change rebuilds the velocity envelope
      for (std::size_t k = 1; k < world.graspsUsed.size(); ++k)
        changes += world.graspsUsed[k].radius != world.graspsUsed[k - 1].radius;
      std::fprintf(stderr, "%s seed %u: %s; %s; xi sd %.3g; the r in use changed %u times\n", w.name, seed,
                   g.message.c_str(), world.estimator().estimate().message.c_str(),
                   std::sqrt(world.estimator().estimate().covariance[3]), changes);
    }
    r_err.push_back(std::abs(g.radius - world.worldTool().radius));
    d0_err.push_back(std::abs(g.d0 - truth_d0));
    r_ok += r_err.back() <= 0.003;
    d0_ok += d0_err.back() <= 0.0001;
    const FrictionFit& fit = world.estimator().estimate();
    const double em = std::abs(fit.mu / spec.true_mu - 1.0), ex = std::abs(fit.xi / spec.true_xi - 1.0);
    mu_err.push_back(em);
    xi_err.push_back(ex);
    within += em <= 0.2 && ex <= 0.2;
    if (fit.covariance_valid && std::abs(fit.xi - spec.true_xi) <= 2.0 * std::sqrt(fit.covariance[3])) ++xi_covered;
  }
  std::printf("| %s | %s | %u/%u | %.0f, %.0f, %.0f, %.0f | %u/%u | %.1f / %.1f (%u/%u) | %.3f / %.3f (%u/%u) | "
              "%.0f %% / %.0f %% | %.0f %% / %.0f %% | %u/%u | %u/%u |\n",
              w.name, measure ? "measured" : "configured", chains, kSeeds, median(per_goal[0]), median(per_goal[1]),
              median(per_goal[2]), median(per_goal[3]), one_shot, kSeeds, 1e3 * median(r_err),
              1e3 * *std::max_element(r_err.begin(), r_err.end()), r_ok, kSeeds, 1e3 * median(d0_err),
              1e3 * *std::max_element(d0_err.begin(), d0_err.end()), d0_ok, kSeeds, 100 * median(mu_err),
              100 * *std::max_element(mu_err.begin(), mu_err.end()), 100 * median(xi_err),
              100 * *std::max_element(xi_err.begin(), xi_err.end()), within, kSeeds, xi_covered, kSeeds);
  std::fflush(stdout);
}
}  // namespace

/// With an argument, only the worlds whose name contains it (PIVOT_BENCH_VERBOSE=1: each seed's grasp;
/// PIVOT_BENCH_NOISE_FREE=1: no finger or velocity error, 0.5 mrad of tag noise).
int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  std::printf("## The grasp, measured (bench_grasp)\n\n");
  std::printf("The chain 0.79 -> 0.05 -> 0.52 (max_attempts 1) -> 1.0 rad from the paper's guess (mu 0.1, xi 1), "
              "%u seeds per world, in worlds gripped elsewhere than config/tool.yaml says (r 0.084, d0 0.0189): "
              "the grasp measured (r from the tag's place, d0 from where the gripper's force rises; executor "
              "grasp/measure true) and not (false). The core session, stages 1-3, planner and estimator on the core "
              "SimWorld (testing/session_sim_world.h): the tag's place with 0.3 mm of noise per frame and a 1 mm "
              "calibration error per world, pads of 10 kN/m read on a 35 N scale (config/sim.yaml world/gripper/*). Errors after the chain: "
              "median / max; chain = every goal but the one-shot reached (the session said so, and the true angle within the tolerance + 0.01 rad of the tag's noise; a missed goal's successor starts where it landed); xi 2 sigma = the fit's 2-sigma "
              "interval holds the world's xi.\n\n", kSeeds);
  std::printf("| world | grasp | chain | median attempts per goal | 0.52 in one | r error mm (within 3 mm) | d0 error mm "
              "(within 0.1 mm) | mu error | xi error | mu, xi within 20 %% | xi 2 sigma |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  const World worlds[] = {{"default", 0.0, 0.0, 0.0001},     {"r - 2 cm", -0.02, 0.0, 0.0001},
                          {"r - 1 cm", -0.01, 0.0, 0.0001},   {"r + 1 cm", 0.01, 0.0, 0.0001},
                          {"r + 2 cm", 0.02, 0.0, 0.0001},    {"d0 - 0.3 mm", 0.0, -0.0003, 0.0001},
                          {"d0 + 0.3 mm", 0.0, 0.0003, 0.0001}, {"finger sd 0.3 mm", 0.0, 0.0, 0.0003},
                          {"regrasp + 1.5 cm after 0.79", 0.0, 0.0, 0.0001, 0.015},
                          {"r 0.064 configured as it is", -0.02, 0.0, 0.0001, 0.0, true}};
  for (const World& w : worlds) {
    if (!only.empty() && std::string(w.name).find(only) == std::string::npos) continue;
    row(w, !w.believed);
    if ((w.dr != 0.0 || w.dd0 != 0.0 || w.regrasp != 0.0) && !w.believed) row(w, false);
  }
  return 0;
}
