// The planner's solvers on a transition table: shortest path (DP), Q-learning, and the success
// probability of an action under actuation noise.
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

template <typename V>
std::string str(V x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

void QLearningConfig::validate() const {
  if (!(alpha > 0.0 && alpha <= 1.0)) fail("q_learning/alpha must be in (0, 1] (got " + str(alpha) + ")");
  if (!(gamma > 0.0 && gamma < 1.0)) fail("q_learning/gamma must be in (0, 1) (got " + str(gamma) + ")");
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) fail("q_learning/epsilon must be in [0, 1] (got " + str(epsilon) + ")");
  if (!(epsilon_decay > 0.0 && epsilon_decay <= 1.0))
    fail("q_learning/epsilon_decay must be in (0, 1] (got " + str(epsilon_decay) + ")");
  if (iterations_per_episode < 1) fail("q_learning/iterations_per_episode must be >= 1 (got " + str(iterations_per_episode) + ")");
  if (max_episodes < 1) fail("q_learning/max_episodes must be >= 1 (got " + str(max_episodes) + ")");
  if (!std::isfinite(initial_value)) fail("q_learning/initial_value must be finite");
}

void NoiseConfig::validate() const {
  if (!(velocity_sigma >= 0.0) || !std::isfinite(velocity_sigma))
    fail("noise/velocity_sigma must be >= 0 (got " + str(velocity_sigma) + ")");
  if (!(finger_sigma >= 0.0) || !std::isfinite(finger_sigma))
    fail("noise/finger_sigma must be >= 0 (got " + str(finger_sigma) + ")");
  if (samples < 1 || samples > 20) fail("noise/samples must be in [1, 20] (got " + str(samples) + ")");
  if (!(max_contact_loss >= 0.0 && max_contact_loss <= 1.0))
    fail("noise/max_contact_loss must be in [0, 1] (got " + str(max_contact_loss) + ")");
  if (!(max_probe_contact_loss >= 0.0 && max_probe_contact_loss <= 1.0))
    fail("noise/max_probe_contact_loss must be in [0, 1] (got " + str(max_probe_contact_loss) + ")");
}

// ---- Dynamic programming ----------------------------------------------------------------------

StepsToGoal solveShortestPath(const TransitionTable& table, const GoalRegion& goal) {
  StepsToGoal out;
  out.steps.assign(table.states(), kUnreachable);
  // A shortest path visits distinct states, so at most states() sweeps can assign anything.
  for (int k = 1; k <= static_cast<int>(table.states()); ++k) {
    bool assigned = false;
    for (std::size_t s = 0; s < table.states(); ++s) {
      if (out.steps[s] != kUnreachable) continue;
      for (std::size_t a = 0; a < table.actions(); ++a) {
        const Transition& t = table.at(s, a);
        if (t.failed()) continue;
        // States assigned k in this sweep never match k - 1, so updating in place is safe.
        const bool done = k == 1 ? goal.contains(t.final_angle)
                                 : (!goal.contains(t.final_angle) && out.steps[t.next_state] == k - 1);
        if (done) {
          out.steps[s] = k;
          assigned = true;
          break;
        }
      }
    }
    if (!assigned) break;
  }
  return out;
}

// ---- Q-learning -------------------------------------------------------------------------------

QLearner::QLearner(const TransitionTable& table, const GoalRegion& goal, int start_state, const QLearningConfig& config)
    : table_(table),
      goal_(goal),
      start_(static_cast<std::size_t>(start_state)),
      actions_(table.actions()),
      config_(config),
      q_(table.states() * table.actions(), config.initial_value),
      rng_(config.seed),
      epsilon_(config.epsilon) {
  config_.validate();
  if (start_state < 0 || start_ >= table.states()) throw std::invalid_argument("Q-learning start state out of range");
}

double QLearner::maxQ(std::size_t s) const {
  const double* row = &q_[s * actions_];
  return *std::max_element(row, row + actions_);
}

std::size_t QLearner::greedyAction(std::size_t s) const {
  const double* row = &q_[s * actions_];
  // max_element returns the first maximum: ties go to the lowest action index.
  return static_cast<std::size_t>(std::max_element(row, row + actions_) - row);
}

void QLearner::runEpisode() {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> any_action(0, actions_ - 1);
  std::size_t s = start_;
  for (int i = 0; i < config_.iterations_per_episode; ++i) {
    // PyBrain's EpsilonGreedyExplorer: explore with probability epsilon, then decay it.
    const std::size_t a = unit(rng_) < epsilon_ ? any_action(rng_) : greedyAction(s);
    epsilon_ *= config_.epsilon_decay;
    const Transition& t = table_.at(s, a);
    const double reward = goal_.reward(t);
    const bool terminal = reward > 0.0 || t.failed();
    // PyBrain's Q learner: Q += alpha (r + gamma max Q(s') - Q); no bootstrap from a terminal.
    double& q = q_[s * actions_ + a];
    const double target = reward + (terminal ? 0.0 : config_.gamma * maxQ(static_cast<std::size_t>(t.next_state)));
    q += config_.alpha * (target - q);
    ++actions_taken_;
    s = terminal ? start_ : static_cast<std::size_t>(t.next_state);
  }
  ++episodes_;
}

int QLearner::trainUntilGreedyReaches(int max_episodes) {
  int run = 0;
  while (run < max_episodes) {
    runEpisode();
    ++run;
    if (greedySteps(start_) != kUnreachable) break;
  }
  return run;
}

int QLearner::greedySteps(std::size_t state) const {
  std::vector<char> visited(table_.states(), 0);
  std::size_t s = state;
  for (int steps = 1; steps <= static_cast<int>(table_.states()); ++steps) {
    visited[s] = 1;
    const Transition& t = table_.at(s, greedyAction(s));
    if (t.failed()) return kUnreachable;
    if (goal_.contains(t.final_angle)) return steps;
    s = static_cast<std::size_t>(t.next_state);
    if (visited[s]) return kUnreachable;  // the greedy policy loops
  }
  return kUnreachable;
}

StepsToGoal QLearner::greedyStepsToGoal() const {
  StepsToGoal out;
  out.steps.resize(table_.states());
  for (std::size_t s = 0; s < table_.states(); ++s) out.steps[s] = greedySteps(s);
  return out;
}

// ---- Robustness ---------------------------------------------------------------------------------

namespace {
/// Nodes and weights (summing to 1) of the n-point Gauss-Hermite rule for N(0, 1): the eigen-
/// values of the Jacobi matrix of the probabilists' Hermite polynomials, and the squared first
/// components of its eigenvectors (Golub-Welsch).
void gaussHermite(int n, std::vector<double>* nodes, std::vector<double>* weights) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) jacobi(k - 1, k) = jacobi(k, k - 1) = std::sqrt(static_cast<double>(k));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  nodes->resize(n);
  weights->resize(n);
  for (int i = 0; i < n; ++i) {
    (*nodes)[i] = eig.eigenvalues()(i);
    (*weights)[i] = eig.eigenvectors()(0, i) * eig.eigenvectors()(0, i);
  }
}
}  // namespace

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

NoiseSamples::NoiseSamples(const NoiseConfig& config) : finger_sigma_(config.finger_sigma) {
  config.validate();
  std::vector<double> xv{0.0}, wv{1.0}, xd{0.0}, wd{1.0};
  if (config.velocity_sigma > 0.0) gaussHermite(config.samples, &xv, &wv);
  if (config.finger_sigma > 0.0) gaussHermite(config.samples, &xd, &wd);
  for (std::size_t i = 0; i < xv.size(); ++i)
    velocity_.push_back({std::max(0.0, 1.0 + config.velocity_sigma * xv[i]), wv[i]});
  for (std::size_t j = 0; j < xd.size(); ++j) finger_.push_back({config.finger_sigma * xd[j], wd[j]});
  samples_ = samplesKeepingContact(std::numeric_limits<double>::infinity());
}

double NoiseSamples::contactLoss(double margin) const {
  if (finger_sigma_ == 0.0) return margin <= 0.0 ? 1.0 : 0.0;
  return normalCdf(-margin / finger_sigma_);
}

std::vector<NoiseSamples::Sample> NoiseSamples::samplesKeepingContact(double margin) const {
  // The nodes that keep contact stand for the whole part of the distribution that does: their
  // weights are scaled to sum to 1 - contactLoss(margin), the exact normal tail.
  double kept = 0.0;
  for (const Node& f : finger_)
    if (f.value < margin) kept += f.weight;
  std::vector<Sample> out;
  const double keep = 1.0 - contactLoss(margin);
  if (!(kept > 0.0) || !(keep > 0.0)) return out;
  for (const Node& f : finger_) {
    if (!(f.value < margin)) continue;
    for (const Node& v : velocity_) out.push_back({v.value, f.value, v.weight * f.weight * keep / kept});
  }
  std::stable_sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.weight > b.weight; });
  return out;
}

double successProbability(const PivotMdp& mdp, double theta, const PivotCommand& action, const GoalRegion& goal,
                          int budget, const StepsToGoal& rest, const NoiseSamples& noise, double at_least) {
  const double d0 = mdp.model().tool.d0;
  const double margin = d0 - action.finger_distance;
  // The mass that loses the tool is known to fail: it never enters `left`.
  double p = 0.0, left = 1.0 - noise.contactLoss(margin);
  for (const NoiseSamples::Sample& n : noise.samplesKeepingContact(margin)) {
    if (at_least > 0.0 && p + left < at_least - 1e-12) return p;  // cannot reach it any more
    left -= n.weight;
    const double d = action.finger_distance + n.finger_error;
    if (d <= 0.0 || d >= d0) continue;  // (a stratum's median keeps contact; rounding aside)
    const Transition t = mdp.evaluate(theta, {action.velocity * n.alpha, d});
    if (t.failed()) continue;
    if (goal.contains(t.final_angle)) {
      p += n.weight;
    } else if (budget > 1) {
      const int r = rest.steps[static_cast<std::size_t>(t.next_state)];
      if (r != kUnreachable && r <= budget - 1) p += n.weight;
    }
  }
  return std::min(1.0, p);
}

}  // namespace baxter_pivoting
