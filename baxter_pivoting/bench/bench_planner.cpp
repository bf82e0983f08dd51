// The planner's time to a usable policy on the paper grid (table build, DP solve, Q-learning
// until its greedy policy matches DP) with and without gravity, and its scaling with the grid.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/util/format.h"

using namespace baxter_pivoting;

namespace {
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// Best wall time of `repeats` runs, ms (the least disturbed by the other processes).
double bestMs(int repeats, const std::function<void()>& fn) {
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    fn();
    best = std::min(best, msSince(t0));
  }
  return best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

PivotModel<double> paperModel(double g_p) {
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(0.00568, 11.976);
  m.gravity = {g_p, 0.0};
  return m;
}

struct QResult {
  double first_reach = 0;  // median episodes until the greedy policy reaches the goal at all
  double episodes = 0, ms = 0, ms_per_episode = 0;
  int reached = 0, runs = 0;
};

/// Q-learning from theta0 = 0 until the greedy policy's steps equal DP's, over several seeds.
QResult qLearningToDpSteps(const TransitionTable& table, const GoalRegion& goal, int dp_steps, int seeds, int max_episodes,
                           double initial_value = QLearningConfig{}.initial_value) {
  std::vector<double> episodes, ms, first;
  QResult out;
  for (int seed = 1; seed <= seeds; ++seed) {
    QLearningConfig c;
    c.seed = static_cast<std::uint64_t>(seed);
    c.initial_value = initial_value;
    QLearner learner(table, goal, 0, c);
    const auto t0 = Clock::now();
    int e = 0, first_reach = 0;
    while (e < max_episodes) {
      learner.runEpisode();
      ++e;
      const int steps = learner.greedySteps(0);
      if (first_reach == 0 && steps != kUnreachable) first_reach = e;
      if (steps == dp_steps) break;
    }
    if (first_reach > 0) first.push_back(first_reach);
    const double t = msSince(t0);
    ++out.runs;
    if (learner.greedySteps(0) == dp_steps) {
      ++out.reached;
      episodes.push_back(e);
      ms.push_back(t);
    }
  }
  if (!first.empty()) out.first_reach = median(first);
  if (!episodes.empty()) {
    out.episodes = median(episodes);
    out.ms = median(ms);
    out.ms_per_episode = out.ms / out.episodes;
  }
  return out;
}

MdpConfig scaled(double state_factor, double velocity_factor) {
  MdpConfig c;
  c.states.step /= state_factor;
  c.velocities.step /= velocity_factor;
  return c;
}
}  // namespace

int main() {
  std::printf("## Planner: time to a usable policy (paper grid, 36 states x 380 actions)\n\n");
  std::printf("From theta0 = 0, delta 0.1 rad, paper tool and friction, one thread, best of repeated runs "
              "(Q-learning: median over 10 seeds of training until its greedy policy from theta0 needs as few "
              "steps as DP's). With gravity the table uses RK4 with max_step 20 ms, relative_step 0.5 "
              "(config/planner.yaml); the horizontal plane uses the closed form. The paper reports 18 ms per "
              "50-iteration episode (PyBrain). \"DP: table to the goal\" is what the planner computes for a new goal: "
              "only the rows of the states up to the goal, each only up to the velocity that overshoots it. "
              "\"first plan()\" adds the robust choice (25 noise samples per candidate action).\n\n");
  std::printf("Stage 2: \"instantaneous\" is the paper's Eq. 7 (MdpConfig's default); \"finite\" the release model's "
              "stop at 1250 rad/s^2 (config/tool.yaml release/*; the envelope's value at theta = 0 on the default start "
              "pose), split as stage 1 makes theta_dot_0 (turn 0.25, along the tool 0.44) and with the fingers opening at "
              "83.3 mm/s under the cruise's curve, integrated with advance() before the free rotation (release_model.h).\n\n");
  std::printf("| stage 2 | plane | target | full table (ms) | DP solve (ms) | DP: table to the goal + solve (ms) | simulate() calls "
              "(to the goal / full) | first plan() of a fresh planner (ms) | DP steps | Q episodes to reach the goal | "
              "Q episodes to DP's steps | "
              "Q training (ms) | Q ms per episode | Q full table + training (ms) | DP speed-up, solve only | "
              "DP speed-up, end to end |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (bool finite : {false, true})
  for (double g : {0.0, -9.81, -1.7}) {
    MdpConfig config;
    // The split and the fingers' opening as on Baxter's default pose at 0.4 rad upward (the envelope's
    // turn 0.25 and along 0.44; the executor's 83.3 mm/s): the planner node's model.
    if (finite) config.stop = StopProfile::finite(1250.0, 0.25, 0.44, 0.0833);
    const PivotMdp mdp(config, paperModel(g));
    std::size_t sims = 0;
    const int repeats = g == 0.0 ? 50 : 10;
    const double build = bestMs(repeats, [&] { sims = TransitionTable(mdp).simulations(); });
    const TransitionTable table(mdp);
    for (double target : {0.52, 0.79}) {
      const GoalRegion goal{target, 0.1};
      int steps = 0;
      const double solve = bestMs(200, [&] { steps = solveShortestPath(table, goal).steps[0]; });
      // What the planner does for a new goal: the rows up to the goal, only as far as it needs.
      std::size_t goal_sims = 0;
      const double to_goal = bestMs(repeats, [&] {
        TransitionTable lazy(mdp, true);
        lazy.ensureForGoal(target + 0.1);
        solveShortestPath(lazy, goal);
        goal_sims = lazy.simulations();
      });
      const double first_plan = bestMs(repeats, [&] {
        PlannerConfig c;
        c.mdp = config;
        c.gravity = {g, 0.0};
        PivotPlanner planner(c, mdp.model().tool, mdp.model().friction);
        PlanRequest r;
        r.current_angle = 0.0;
        r.target_angle = target;
        planner.plan(r);
      });
      const QResult q = qLearningToDpSteps(table, goal, steps, 10, 20000);
      std::printf("| %s | %s | %.2f | %.3f | %.4f | %.3f | %zu / %zu | %.3f | %d | ", finite ? "finite" : "instantaneous",
                  g == 0.0 ? "horizontal" : (g < -5 ? "g_p -9.81" : "g_p -1.7"), target, build, solve, to_goal, goal_sims,
                  sims, first_plan, steps);
      if (q.reached == 0) {
        std::printf("%.0f | not reached in 20000 | - | - | - | - | - |\n", q.first_reach);
      } else {
        std::printf("%.0f | %.0f (%d/%d seeds) | %.2f | %.4f | %.2f | %.0fx | %.1fx |\n", q.first_reach, q.episodes, q.reached, q.runs, q.ms,
                    q.ms_per_episode, build + q.ms, q.ms / solve, (build + q.ms) / to_goal);
      }
    }
  }

  std::printf("\n## Planner: Q-learning's initial value\n\n");
  std::printf("Seeds (of 10) whose greedy policy from theta0 = 0 reaches DP's steps-to-goal within 5000 episodes, horizontal "
              "plane, PyBrain's alpha, gamma, epsilon and decay. With an all-zero table the first goal hit makes its action "
              "greedy at once, but some seeds settle on a longer plan before exploration fades (epsilon x 0.9999 per "
              "action) and never reach DP's steps; the optimistic 1 (PyBrain's examples, our default) tries every "
              "action first.\n\n");
  std::printf("| target | DP steps | initial 1: seeds, median episodes | initial 0: seeds, median episodes |\n|---|---:|---:|---:|\n");
  {
    const PivotMdp mdp(MdpConfig{}, paperModel(0.0));
    const TransitionTable table(mdp);
    for (double target : {0.52, 0.79, 1.2}) {
      const GoalRegion goal{target, 0.1};
      const int steps = solveShortestPath(table, goal).steps[0];
      const QResult one = qLearningToDpSteps(table, goal, steps, 10, 5000, 1.0);
      const QResult zero = qLearningToDpSteps(table, goal, steps, 10, 5000, 0.0);
      std::printf("| %.2f | %d | %d, %.0f | %d, %s |\n", target, steps, one.reached, one.episodes, zero.reached,
                  zero.reached ? formatNumber(static_cast<int>(zero.episodes)).c_str() : "-");
    }
  }

  std::printf("\n## Planner: scaling with states x actions\n\n");
  std::printf("Table build and DP solve (target 0.79 from every state) for the paper grid and for finer state and "
              "velocity grids of about 10x and 100x the states x actions.\n\n");
  std::printf("| plane | states | actions | states x actions | x paper | table build (ms) | ns per entry | DP solve (ms) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  const struct {
    double sf, vf;
  } grids[] = {{1, 1}, {2, 5}, {10, 10}};
  for (double g : {0.0, -9.81}) {
    double base = 0;
    for (const auto& k : grids) {
      const PivotMdp mdp(scaled(k.sf, k.vf), paperModel(g));
      const std::size_t n = mdp.states().size() * mdp.actions().size();
      if (base == 0) base = static_cast<double>(n);
      const int repeats = n > 1000000 ? 1 : (n > 100000 ? 3 : 10);
      const double build = bestMs(repeats, [&] { TransitionTable t(mdp); });
      const TransitionTable table(mdp);
      const double solve = bestMs(repeats * 3, [&] { solveShortestPath(table, GoalRegion{0.79, 0.1}); });
      std::printf("| %s | %zu | %zu | %zu | %.1f | %.2f | %.0f | %.3f |\n", g == 0.0 ? "horizontal" : "g_p -9.81",
                  mdp.states().size(), mdp.actions().size(), n, n / base, build, build * 1e6 / n, solve);
    }
  }
  return 0;
}
