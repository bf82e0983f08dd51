// The discretised pivoting problem of the paper (Sec. IV-B): states are a grid of tool angles,
// actions a grid of (initial angular velocity, finger distance) pairs (Eq. 8), the transition of
// an action is the dynamics core's final angle, and the reward is Eq. 9 (1 inside the goal
// tolerance, 0 elsewhere; the goal is terminal).
//
// The transition table is the expensive part (one `simulate()` per state and action) and does not
// depend on the target, so it is built once per model and shared by every goal.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"

namespace baxter_pivoting {

/// Values min, min + step, ..., max (the count is rounded, so max need not be an exact multiple
/// within 1e-9 of a step).
struct GridSpec {
  double min = 0.0;
  double max = 0.0;
  double step = 1.0;
};

/// A uniform grid of values. Validated on construction (throws std::invalid_argument naming
/// `name`, e.g. "states/step").
class UniformGrid {
 public:
  UniformGrid() = default;
  UniformGrid(const GridSpec& spec, const std::string& name);

  std::size_t size() const { return count_; }
  double value(std::size_t i) const { return spec_.min + spec_.step * static_cast<double>(i); }
  double min() const { return spec_.min; }
  double max() const { return value(count_ - 1); }
  double step() const { return spec_.step; }
  /// The index of the grid value nearest to x, or -1 when x lies more than half a step outside
  /// the grid (or is not finite).
  int nearest(double x) const;

 private:
  GridSpec spec_;
  std::size_t count_ = 0;
};

/// One control action, a = (theta_dot_0, d) (Eq. 8).
struct PivotCommand {
  double velocity;         ///< rad/s, initial angular velocity of the tool
  double finger_distance;  ///< m
};

/// Settings of the discretised problem (config/planner.yaml).
struct MdpConfig {
  GridSpec states{0.0, 1.75, 0.05};       ///< tool angles, rad (paper: 36 states)
  GridSpec velocities{0.0, 15.0, 0.2};    ///< rad/s (paper: 76 values)
  std::vector<double> finger_distances{0.0171, 0.0175, 0.0179, 0.0183, 0.0187};  ///< m
  double tolerance = 0.1;                 ///< delta of Eq. 9, rad
  /// Integration for tables with gravity (the horizontal plane uses the closed form). Coarser than
  /// the core's default: test_pivot_mdp measures the difference.
  IntegrationOptions integration = coarseIntegration();
  /// The arm's deliverable |theta_dot_0| per tool angle and direction (velocity_envelope.h): an
  /// action beyond it at a state is not in that state's action set (a failed transition), so the
  /// planner plans within what the executor can deliver. Empty: every grid velocity is allowed.
  VelocityEnvelope envelope;
  /// Stage 2 as the arm performs it (dynamics/release_model.h): the gripper's stop. Instantaneous
  /// is the paper's model; with `stop_from_envelope` the envelope's deceleration at each tool angle
  /// and direction replaces `stop.deceleration` where the envelope has one.
  StopProfile stop;
  bool stop_from_envelope = false;

  /// The stop an action of `velocity` from `theta` ends with.
  StopProfile stopAt(double theta, double velocity) const {
    return stopFor(envelope, stop_from_envelope, stop, theta, velocity);
  }

  static IntegrationOptions coarseIntegration() {
    IntegrationOptions o;
    o.max_step = 0.02;
    o.relative_step = 0.5;
    o.max_time = 3.0;
    return o;
  }
  /// Throws std::invalid_argument naming the bad setting by its parameter name.
  void validate(const ToolParameters& tool) const;
};

/// The action grid: index a = velocity_index * finger_distances.size() + distance_index, so a low
/// index means a slow action with a firm grip (the tie-break of the greedy policies).
class ActionGrid {
 public:
  ActionGrid() = default;
  ActionGrid(const UniformGrid& velocities, const std::vector<double>& finger_distances);

  std::size_t size() const { return velocities_.size() * distances_.size(); }
  PivotCommand operator[](std::size_t a) const {
    return {velocities_.value(a / distances_.size()), distances_[a % distances_.size()]};
  }
  const UniformGrid& velocities() const { return velocities_; }
  const std::vector<double>& fingerDistances() const { return distances_; }

 private:
  UniformGrid velocities_;
  std::vector<double> distances_;
};

/// What one action does from one angle.
struct Transition {
  double final_angle = 0.0;  ///< rad, exact model prediction (NaN when the tool never stops)
  float stop_time = 0.0f;    ///< s after release
  int next_state = -1;       ///< grid index of the final angle; -1 = failure (left the range)
  PivotOutcome outcome = PivotOutcome::kHeld;

  bool failed() const { return next_state < 0; }
  /// The tool came to rest (held, or slipping back under gravity), wherever that is.
  bool stopped() const { return outcome == PivotOutcome::kHeld || outcome == PivotOutcome::kSlipsBack; }
  /// Held by static friction at the stop (false: the executor must close the fingers in time).
  bool heldAtStop() const { return outcome == PivotOutcome::kHeld; }
};

/// The goal region of Eq. 9: |theta - target| <= tolerance.
struct GoalRegion {
  double target = 0.0;
  double tolerance = 0.1;
  bool contains(double angle) const { return std::abs(angle - target) <= tolerance; }
  /// Reward of Eq. 9 for a transition: 1 when it lands (exactly, not snapped) inside the goal.
  double reward(const Transition& t) const { return !t.failed() && contains(t.final_angle) ? 1.0 : 0.0; }
};

/// The discretised problem for one model: grids, the model and the integration settings.
class PivotMdp {
 public:
  PivotMdp(const MdpConfig& config, const PivotModel<double>& model);

  const UniformGrid& states() const { return states_; }
  const ActionGrid& actions() const { return actions_; }
  const PivotModel<double>& model() const { return model_; }
  const MdpConfig& config() const { return config_; }

  /// The exact prediction of one action from any angle (the dynamics core's simulate()), with the
  /// final angle snapped to the state grid; outside the range, never stopping, or fingers not
  /// touching the tool is a failure.
  Transition evaluate(double theta, const PivotCommand& action) const;

 private:
  MdpConfig config_;
  PivotModel<double> model_;
  UniformGrid states_;
  ActionGrid actions_;
};

/// Every (state, action) transition of an MDP, row-major by state, computed on demand.
///
/// For one finger distance the final angle grows with the initial velocity (phase-plane
/// trajectories never cross). Each (state, finger distance) pair is therefore filled from the
/// slowest velocity up, and stops:
///  - for good once a velocity carries the tool past the end of the range: every faster one is
///    marked failed unsimulated;
///  - for now once a final angle passes the `limit` a caller asked for (ensure()); a later call
///    with a higher limit continues from there. Entries not computed yet read as failures.
/// With non-negative velocities the tool only turns forwards, so a goal needs nothing beyond the
/// grid state just above it: the planner asks for that much only, and the DP answer is the same
/// as on the full table (tested).
class TransitionTable {
 public:
  /// The full table (every row to the end of the range).
  explicit TransitionTable(const PivotMdp& mdp);
  /// An empty table to fill with ensure() / ensureAll().
  TransitionTable(const PivotMdp& mdp, bool lazy);

  /// Computes every transition from state `s` whose final angle stays <= `limit` (and, per finger
  /// distance, the first one beyond it). Negative velocities, if configured, are filled whole.
  void ensure(std::size_t s, double limit);
  /// ensure() for the states [first, last), the (state, finger distance) pairs shared out over
  /// `threads` threads (0: one per hardware thread). The entries are the same whatever the count.
  void ensureRows(std::size_t first, std::size_t last, double limit, unsigned threads = 0);
  /// ensure() every state to the end of the range: the full table.
  void ensureAll();
  /// What a goal reaching up to `goal_upper_angle` needs of a forward-only table: the rows of the
  /// states up to it, each up to limitFor(it) (ensureRows); the full table otherwise.
  void ensureForGoal(double goal_upper_angle);
  /// The `limit` for ensure() that is enough for a goal: half a step above the highest grid
  /// value inside the goal (a final angle beyond it snaps to a state above the goal).
  double limitFor(double goal_upper_angle) const;
  /// Whether a goal may use ensure()'s limit at all: only when no velocity is negative.
  bool forwardOnly() const { return first_nonneg_ == 0; }

  /// One row of transitions from an arbitrary (off-grid) angle, computed up to `limit`.
  static std::vector<Transition> row(const PivotMdp& mdp, double theta,
                                     double limit = std::numeric_limits<double>::infinity());

  std::size_t states() const { return states_; }
  std::size_t actions() const { return actions_; }
  const Transition& at(std::size_t s, std::size_t a) const { return table_[s * actions_ + a]; }
  /// simulate() calls made so far (the rest were pruned or not needed yet).
  std::size_t simulations() const { return simulations_; }

 private:
  /// How far one (state, finger distance) pair is filled along the non-negative velocities.
  struct Frontier {
    std::size_t next = 0;  ///< velocity indices (from the first non-negative) computed so far
    double reach = -std::numeric_limits<double>::infinity();  ///< final angle of the last one
    bool done = false;     ///< all computed, or past the range end (the rest failed)
    bool negatives_done = false;
  };
  static std::size_t extend(const PivotMdp& mdp, double theta, std::size_t id, double limit, Frontier* f,
                            Transition* row);
  static Transition notComputed();

  const PivotMdp* mdp_;
  std::size_t states_ = 0, actions_ = 0, simulations_ = 0, first_nonneg_ = 0;
  std::vector<Transition> table_;
  std::vector<Frontier> frontiers_;  // per (state, finger distance)
};

}  // namespace baxter_pivoting
