// The pivot planner (paper Sec. IV-B): which initial angular velocity and finger distance take the
// tool from its current angle to the target?
//
// Two solvers work on the same transition table (pivot_mdp.h):
//  - exact dynamic programming (the default): the fewest actions from every grid state, and among
//    the equally short actions the most robust one under the actuation noise of Sec. III-D;
//  - tabular Q-learning as in the paper (PyBrain's Q learner and epsilon-greedy explorer),
//    learned from the model only.
// `PivotPlanner::plan` is the public entry: it validates the request, caches the table per model
// and the policies per goal, and never throws for bad input (success = false with a message).
#pragma once

#include <cstdint>
#include <limits>
#include <list>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "baxter_pivoting/planner/pivot_mdp.h"
#include "baxter_pivoting/util/copy_fields.h"

namespace baxter_pivoting {

/// Steps to the goal of a state (or a request) from which the goal cannot be reached.
constexpr int kUnreachable = -1;

/// PyBrain's Q(alpha, gamma) with EpsilonGreedyExplorer(epsilon, decay) defaults, the paper's
/// 50 iterations per episode.
struct QLearningConfig {
  double alpha = 0.5;
  double gamma = 0.99;
  double epsilon = 0.3;
  double epsilon_decay = 0.9999;  ///< epsilon is multiplied by this after every action
  int iterations_per_episode = 50;
  int max_episodes = 1000;        ///< the planner trains this many episodes per goal
  /// Every Q entry before learning. 1 (the largest return) as PyBrain's own examples do
  /// (`controller.initialize(1.)`): optimistic values make the greedy policy try every action.
  double initial_value = 1.0;
  std::uint64_t seed = 1;
  void validate() const;
};

/// Actuation noise (Sec. III-D): the executed velocity is alpha * commanded, alpha ~ N(1,
/// velocity_sigma); the finger distance is off by N(0, finger_sigma). The model is evaluated on
/// `samples` Gauss-Hermite nodes per dimension (samples^2 pivots per action) and integrated
/// between them (NoiseModel); the loss of contact, d + error >= d0, is the exact normal tail.
struct NoiseConfig {
  double velocity_sigma = 0.05;
  double finger_sigma = 0.0005;  ///< m, the gripper accuracy the paper measured
  int samples = 5;
  /// The robust choice avoids actions whose probability of losing the tool, P(d + error >= d0),
  /// exceeds this, whenever an equally short action stays below it.
  double max_contact_loss = 0.01;
  /// Method dp: a plan whose every grip stays within max_contact_loss comes before a shorter one
  /// that does not, when it fits the request's max_steps (false: the shortest plan first, the
  /// paper's objective, then the safest of its equally short actions).
  bool keep_tool_first = true;
  /// The identification probe (explore_away_from) is chosen among the finger distances whose
  /// P(d + error >= d0) stays below this (all of them if none does). Looser than the robust
  /// choice's limit: a probe far from the distances tried is what separates mu from xi.
  double max_probe_contact_loss = 0.05;
  void validate() const;
};

struct PlannerConfig {
  MdpConfig mdp;
  QLearningConfig q_learning;
  NoiseConfig noise;
  InPlaneGravity gravity;      ///< used when a request's gravity is NaN
  std::string method = "dp";   ///< "dp" | "q_learning"
  std::size_t max_cached_models = 8;  ///< transition tables kept (one per gravity in use)
  /// While the estimate is a guess (PivotPlanner::setCoulombBound), the first step only takes
  /// actions that stay inside the state grid under the Coulomb-only model (false: no such bound;
  /// config/planner.yaml's default, which the MuJoCo world's Fig. 9 turns on).
  bool coulomb_bound = false;
  /// rad: how far beyond the state grid the bounded landing may go (the estimator measures
  /// limits/angle_margin = 1 rad beyond it). 0: inside the grid, where the next plan can start: at
  /// 0.75 the Coulomb-only core world landed at 2.1 rad in 2 of 10 runs, where the envelope's
  /// downward pivots (5.6 rad/s) cannot bring the tool back into the grid, and the goal aborted.
  double coulomb_bound_margin = 0.0;
  /// Throws std::invalid_argument naming the bad setting.
  void validate(const ToolParameters& tool) const;
};

// ---- Dynamic programming ----------------------------------------------------------------------

/// Fewest steps to the goal from every grid state (kUnreachable when none). A step that lands
/// (exactly) inside the goal counts 1; otherwise the snapped next state's count plus 1.
struct StepsToGoal {
  std::vector<int> steps;
  /// The steps taking transition `t` first needs (kUnreachable when it leads nowhere).
  int via(const Transition& t, const GoalRegion& goal) const {
    if (t.failed()) return kUnreachable;
    if (goal.contains(t.final_angle)) return 1;
    const int rest = steps[static_cast<std::size_t>(t.next_state)];
    return rest == kUnreachable ? kUnreachable : rest + 1;
  }
};

/// Shortest path (unit-cost value iteration) over the table: sweep k = 1, 2, ... assigns k to the
/// states with an action whose outcome needs k - 1 more; stops when a sweep assigns nothing.
/// `usable` (one flag per action; empty: all): the actions the paths may take.
StepsToGoal solveShortestPath(const TransitionTable& table, const GoalRegion& goal,
                              const std::vector<bool>& usable = {});

// ---- Q-learning -------------------------------------------------------------------------------

/// Tabular Q-learning on the table, episodes starting at `start_state`.
class QLearner {
 public:
  QLearner(const TransitionTable& table, const GoalRegion& goal, int start_state, const QLearningConfig& config);

  /// One episode of `iterations_per_episode` actions from the start state; the goal (reward 1)
  /// and a failure (reward 0) are terminal, after which the tool is reset to the start.
  void runEpisode();
  /// Runs episodes until the greedy policy reaches the goal from the start (checked after each
  /// episode) or `max_episodes` have run. Returns the episodes run.
  int trainUntilGreedyReaches(int max_episodes);

  /// The greedy action (ties to the lowest index, as the issue asks).
  std::size_t greedyAction(std::size_t state) const;
  /// Steps the greedy policy takes from `state` to the goal on the table, kUnreachable when it
  /// fails, leaves the range or loops.
  int greedySteps(std::size_t state) const;
  /// greedySteps for every state.
  StepsToGoal greedyStepsToGoal() const;

  int episodes() const { return episodes_; }
  long actionsTaken() const { return actions_taken_; }
  double epsilon() const { return epsilon_; }
  double q(std::size_t s, std::size_t a) const { return q_[s * actions_ + a]; }

 private:
  double maxQ(std::size_t s) const;
  const TransitionTable& table_;
  GoalRegion goal_;
  std::size_t start_, actions_;
  QLearningConfig config_;
  std::vector<double> q_;
  std::mt19937_64 rng_;
  double epsilon_;
  int episodes_ = 0;
  long actions_taken_ = 0;
};

// ---- Robustness under actuation noise ---------------------------------------------------------

/// The noise of NoiseConfig as the planner integrates it: where each dimension is evaluated (its
/// Gauss-Hermite nodes, Golub-Welsch, in standard deviations) and the exact loss of contact.
///
/// A success is an indicator (the tool lands inside an interval), which a Gauss-Hermite sum
/// integrates badly: five nodes put all the mass beyond 1.36 sd on one node, and predicted 0.64
/// where 0.53 of the draws landed within delta. So the nodes only sample the landing angle, which
/// is smooth in both noises; successProbability interpolates it between them and integrates the
/// indicator of the interpolated angle against the two normal densities (exactly along the
/// velocity factor, in fine cells along the finger error).
class NoiseModel {
 public:
  explicit NoiseModel(const NoiseConfig& config);
  double velocitySigma() const { return velocity_sigma_; }
  double fingerSigma() const { return finger_sigma_; }
  /// Where the landing angle is evaluated, in standard deviations, ascending ({0} when the sd is 0).
  const std::vector<double>& velocityNodes() const { return velocity_nodes_; }
  const std::vector<double>& fingerNodes() const { return finger_nodes_; }
  /// P(finger error >= margin): the probability that the fingers lose the tool, exactly.
  double contactLoss(double margin) const;

 private:
  double velocity_sigma_, finger_sigma_;
  std::vector<double> velocity_nodes_, finger_nodes_;
};

/// The standard normal's cumulative distribution.
double normalCdf(double z);

/// Probability that `action` from `theta` succeeds under the noise: keeps contact, and lands inside
/// the goal, or, when the plan allows `budget` > 1 steps, in a state from which `rest` needs at
/// most budget - 1.
/// With `at_least` > 0 it may stop early, returning some value below `at_least`, once the finger
/// error's cells left (heaviest first) cannot lift it to `at_least` — for comparing candidates.
double successProbability(const PivotMdp& mdp, double theta, const PivotCommand& action, const GoalRegion& goal,
                          int budget, const StepsToGoal& rest, const NoiseModel& noise, double at_least = 0.0);

// ---- The planner --------------------------------------------------------------------------------

struct PlanRequest {
  double current_angle = 0.0;  ///< rad
  double target_angle = 0.0;   ///< rad
  double tolerance = 0.0;      ///< rad; 0 = the configured delta
  double gravity = std::numeric_limits<double>::quiet_NaN();  ///< g_p, m/s^2; NaN = configured
  double gravity_direction = 0.0;                              ///< rad (used with a finite gravity)
  std::string method;          ///< "dp" | "q_learning"; empty = configured
  /// Identification (finger distances already tried, m): when not empty, the first step may use
  /// only the configured finger distance farthest from all of these, so that successive attempts
  /// tell the viscous (mu) and Coulomb (xi) friction apart. Method dp only.
  std::vector<double> explore_away_from;
  /// When no plan reaches the target under the model, answer the first step's action whose
  /// predicted landing lies closest to it (steps_to_goal kUnreachable, success true) instead of
  /// failing; still a failure when no action moves the tool closer. For a model that may be wrong
  /// (a friction estimate not yet identified): the pivot teaches the estimator what the world does.
  bool closest_if_unreachable = false;
  /// The steps the plan may take (the executor: the goal's attempts left); 0 = any. A plan that
  /// keeps the tool (NoiseConfig::keep_tool_first) is preferred only within it; a shorter plan
  /// is still answered when it alone fits.
  int max_steps = 0;
  /// m, the grasp to plan with (the executor's measured r and d0, execution/grasp_belief.h); either
  /// 0: the configured tool's. Answered by GraspPlanners (planner/grasp_planners.h).
  double grasp_radius = 0.0;
  double grasp_d0 = 0.0;
};

struct PlanAnswer {
  bool success = false;
  std::string message;
  double initial_velocity = 0.0;     ///< rad/s
  double finger_distance = 0.0;      ///< m
  double predicted_angle = 0.0;      ///< rad (exact model, not snapped)
  double predicted_stop_time = 0.0;  ///< s after release
  bool held_at_stop = true;          ///< false: gravity pulls the tool back, close at the stop time
  int steps_to_goal = kUnreachable;  ///< 0 = already there, 1 = this action reaches the goal
  double success_probability = 0.0;  ///< under the noise, the loss of contact counted
  double contact_loss_probability = 0.0;  ///< P(d + finger error >= d0): the fingers lose the tool
  /// The Coulomb bound (PivotPlanner::setCoulombBound) was on for this first step.
  bool coulomb_bounded = false;
  double mu = 0.0, xi = 0.0;         ///< friction used
};

/// The action fields every answer to a plan carries, from one answer type to another (PlanAnswer,
/// the PlanPivot service response, the executor's PlannedPivot): success, message, the action
/// (initial_velocity, finger_distance), predicted_stop_time, steps_to_goal, success_probability,
/// contact_loss_probability, coulomb_bounded.
#define BAXTER_PIVOTING_PLANNED_ACTION_FIELDS(X) \
  X(success) X(message) X(initial_velocity) X(finger_distance) X(predicted_stop_time) X(steps_to_goal) \
  X(success_probability) X(contact_loss_probability) X(coulomb_bounded)

template <typename To, typename From>
To& copyPlannedAction(const From& from, To& to) {
  BAXTER_PIVOTING_PLANNED_ACTION_FIELDS(BAXTER_PIVOTING_COPY_FIELD)
  return to;
}

/// A PlanRequest from the PlanPivot service request (or any type with its fields).
#define BAXTER_PIVOTING_PLAN_REQUEST_FIELDS(X) \
  X(current_angle) X(target_angle) X(tolerance) X(gravity) X(gravity_direction) X(method) X(explore_away_from) \
  X(closest_if_unreachable) X(max_steps) X(grasp_radius) X(grasp_d0)

template <typename From>
PlanRequest toPlanRequest(const From& from) {
  PlanRequest to;
  BAXTER_PIVOTING_PLAN_REQUEST_FIELDS(BAXTER_PIVOTING_COPY_FIELD)
  return to;
}

/// An answer with success = false and `message`.
PlanAnswer failedPlan(const std::string& message);

/// The entry of `distances` farthest from every value of `tried` (maximin; ties to the firmest,
/// i.e. the first). NaN when `distances` is empty.
double farthestFingerDistance(const std::vector<double>& distances, const std::vector<double>& tried);

class PivotPlanner {
 public:
  /// Throws std::invalid_argument when the configuration, tool or friction is invalid.
  PivotPlanner(const PlannerConfig& config, const ToolParameters& tool, const FrictionParameters<double>& friction);

  /// Never throws for bad requests: success = false with a message naming the problem.
  PlanAnswer plan(const PlanRequest& request);

  /// A new friction estimate: used from the next plan; drops every table, policy and answer when
  /// it differs from the current one. Throws std::invalid_argument (and keeps the old one) when
  /// invalid.
  void setFriction(const FrictionParameters<double>& friction);
  const FrictionParameters<double>& friction() const { return friction_; }
  const PlannerConfig& config() const { return config_; }

  /// Whether the transitions model stage 1's ramp slip (StopProfile::withRamp) with the configured
  /// grip (config().mdp.stop.grip_distance at construction; on when there is one). The node turns
  /// it on only for an identified estimate: whether the closed grip holds is a matter of xi, and
  /// from a guess (the paper's xi = 1 holds a tenth of the ramp's torque) the slip it predicts
  /// would leave every goal unreachable that the first pivots show to be easy. Drops every table,
  /// policy and answer when it changes.
  void setRampSlip(bool on);
  bool rampSlip() const { return config_.mdp.stop.grip_distance > 0.0; }

  /// Whether the estimate is a guess whose viscous term may not exist: then (with
  /// PlannerConfig::coulomb_bound) every first step also lands inside the state grid under the
  /// Coulomb-only belief, mu at kCoulombOnlyMu with `xi` (the estimator's
  /// FrictionFit::xi_coulomb_only, the xi that explains its observations with no viscous friction;
  /// <= 0: the estimate's xi). For the data behind it, mu -> 0 predicts the largest landing of a
  /// faster or wider pivot (the friction torque grows with mu), so such a step lands where the
  /// camera can still measure it, and where the next plan can start, whatever the viscous part
  /// turns out to be. A world with no viscous friction (the MuJoCo world) turns the paper's guess's
  /// 0.034 rad shot 2.8 rad. The node turns it on until the estimate is identified. Drops every
  /// table, policy and answer when it changes. Not for a one-shot request (max_steps 1): the
  /// bound protects the attempts after the step, and there are none.
  void setCoulombBound(bool on, double xi = 0.0);
  bool coulombBound() const { return coulomb_bound_; }
  /// N m s/rad: the viscous coefficient of the Coulomb-only model (the estimator's mu_min).
  static constexpr double kCoulombOnlyMu = 1e-5;

  struct Stats {
    std::size_t tables_built = 0;
    std::size_t dp_solves = 0;
    std::size_t q_trainings = 0;
    std::size_t answer_cache_hits = 0;
  };
  const Stats& stats() const { return stats_; }

  /// The full transition table for a gravity (built on first use) — for tests and benches.
  const TransitionTable& table(const InPlaneGravity& gravity) {
    ModelCache& m = model(gravity);
    m.table.ensureAll();
    return m.table;
  }

 private:
  struct QPolicy {
    std::size_t first_action;
    StepsToGoal steps;
    int episodes;
  };
  struct ModelCache {
    ModelCache(const MdpConfig& config, const PivotModel<double>& model) : mdp(config, model), table(mdp, true) {}
    PivotMdp mdp;
    TransitionTable table;
    std::map<std::pair<double, double>, StepsToGoal> dp;             // by (target, tolerance)
    std::map<std::pair<double, double>, StepsToGoal> dp_keeping;     // the same, by grips that keep the tool
    std::vector<bool> keeps;  // per action of mdp: keepsTheTool(its finger distance), set once with the table
    std::map<std::tuple<double, double, std::size_t>, QPolicy> q;    // by (target, tolerance, start)
    std::unique_ptr<PivotMdp> coulomb;  // the Coulomb-only model (setCoulombBound), when the bound is on
  };
  using AnswerKey = std::tuple<std::string, double, double, double, double, double, double, bool, int>;

  ModelCache& model(const InPlaneGravity& gravity);
  /// `only_distance`: NaN = any finger distance, else the first step must use this one.
  /// `closest`: PlanRequest::closest_if_unreachable.
  /// `max_steps`: PlanRequest's (0 = any).
  PlanAnswer solve(const std::string& method, double current, const GoalRegion& goal, const InPlaneGravity& gravity,
                   double only_distance, bool closest, int max_steps);
  /// DP's shortest paths to `goal` on `m`'s table, solved on first use.
  const StepsToGoal& shortestPaths(ModelCache& m, const GoalRegion& goal);
  PlanAnswer planDp(ModelCache& m, double current, const GoalRegion& goal, double only_distance, bool closest,
                    int max_steps);
  PlanAnswer planQLearning(ModelCache& m, double current, const GoalRegion& goal, bool closest);
  /// The unreachable target's answer: the failure `why`, or with `closest` the action of `row`
  /// (restricted to `only_distance` unless NaN) landing closest to the target, if closer than `current`.
  PlanAnswer unreachableAnswer(const ModelCache& m, double current, const GoalRegion& goal,
                               const std::vector<Transition>& row, double only_distance, bool closest,
                               const std::string& why, const std::vector<bool>& bounded = {},
                               const std::vector<double>& coulomb_landings = {}) const;
  std::vector<Transition> rowFrom(const ModelCache& m, double current, double limit) const;
  /// Per action of m.mdp: whether a first step from `current` may take it under the Coulomb bound
  /// (all true without the bound).
  /// `landings` (if given): each action's landing under the Coulomb-only belief (empty without the
  /// bound). `apply` false: no bound (all true).
  std::vector<bool> withinCoulombBound(const ModelCache& m, double current, std::vector<double>* landings = nullptr,
                                       bool apply = true) const;
  /// Whether a pivot at `finger_distance` loses the tool at most noise/max_contact_loss of the time.
  bool keepsTheTool(double finger_distance) const;
  /// The identification probe's finger distance: farthest from `tried` among those within
  /// noise/max_probe_contact_loss of losing the tool (among all when none is).
  double probeDistance(const std::vector<double>& tried) const;
  /// How deep `angle` lies inside the region where a first step of a `budget`-step plan succeeds
  /// (the goal, or grid states needing at most budget - 1 more), rad; negative outside.
  double successMargin(const ModelCache& m, double angle, const GoalRegion& goal, int budget,
                       const StepsToGoal& steps) const;
  PlanAnswer answerFor(const ModelCache& m, double current, const Transition& t, const PivotCommand& a, int steps,
                       double probability) const;
  std::string unreachableMessage(const ModelCache& m, double current, const GoalRegion& goal) const;

  PlannerConfig config_;
  double ramp_grip_ = 0.0;  ///< the configured stage-1 grip (m), kept while setRampSlip(false)
  bool coulomb_bound_ = false;  ///< setCoulombBound
  double coulomb_xi_ = 0.0;     ///< setCoulombBound's xi (<= 0: the estimate's)
  ToolParameters tool_;
  FrictionParameters<double> friction_;
  NoiseModel noise_;
  std::map<std::pair<double, double>, std::unique_ptr<ModelCache>> models_;  // by (g_p, direction)
  std::list<std::pair<double, double>> model_use_;  // least recently used first
  std::map<AnswerKey, PlanAnswer> answers_;
  Stats stats_;
};

}  // namespace baxter_pivoting
