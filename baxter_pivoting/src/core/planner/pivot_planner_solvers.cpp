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

StepsToGoal solveShortestPath(const TransitionTable& table, const GoalRegion& goal, const std::vector<bool>& usable) {
  if (!usable.empty() && usable.size() != table.actions())
    throw std::invalid_argument("solveShortestPath: " + std::to_string(usable.size()) + " usable flags for " +
                                std::to_string(table.actions()) + " actions");
  StepsToGoal out;
  out.steps.assign(table.states(), kUnreachable);
  // A shortest path visits distinct states, so at most states() sweeps can assign anything.
  for (int k = 1; k <= static_cast<int>(table.states()); ++k) {
    bool assigned = false;
    for (std::size_t s = 0; s < table.states(); ++s) {
      if (out.steps[s] != kUnreachable) continue;
      for (std::size_t a = 0; a < table.actions(); ++a) {
        if (!usable.empty() && !usable[a]) continue;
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

NoiseModel::NoiseModel(const NoiseConfig& config)
    : velocity_sigma_(config.velocity_sigma), finger_sigma_(config.finger_sigma) {
  config.validate();
  std::vector<double> weights;
  velocity_nodes_ = {0.0};
  finger_nodes_ = {0.0};
  if (velocity_sigma_ > 0.0) gaussHermite(config.samples, &velocity_nodes_, &weights);
  if (finger_sigma_ > 0.0) gaussHermite(config.samples, &finger_nodes_, &weights);
  std::sort(velocity_nodes_.begin(), velocity_nodes_.end());
  std::sort(finger_nodes_.begin(), finger_nodes_.end());
}

double NoiseModel::contactLoss(double margin) const {
  if (finger_sigma_ == 0.0) return margin <= 0.0 ? 1.0 : 0.0;
  return normalCdf(-margin / finger_sigma_);
}

namespace {
/// Beyond this many standard deviations the normal's mass (< 1e-15) is left out.
constexpr double kNormalSpan = 8.0;
/// Cells per interval between two finger-error nodes (and in each tail) for the midpoint rule.
constexpr int kFingerCells = 8;

struct Interval {
  double lo, hi;
};

/// The landing angles that count as a success, as sorted disjoint intervals: the goal itself, and
/// with budget > 1 every state from which `rest` needs at most budget - 1 (the angles that snap to
/// it, half a grid step either side: UniformGrid::nearest).
std::vector<Interval> successAngles(const PivotMdp& mdp, const GoalRegion& goal, int budget, const StepsToGoal& rest) {
  std::vector<Interval> set{{goal.target - goal.tolerance, goal.target + goal.tolerance}};
  if (budget > 1) {
    const UniformGrid& states = mdp.states();
    const double half = 0.5 * states.step();
    for (std::size_t s = 0; s < states.size() && s < rest.steps.size(); ++s) {
      const int r = rest.steps[s];
      if (r != kUnreachable && r <= budget - 1) set.push_back({states.value(s) - half, states.value(s) + half});
    }
  }
  std::sort(set.begin(), set.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> merged;
  for (const Interval& i : set) {
    if (!merged.empty() && i.lo <= merged.back().hi) merged.back().hi = std::max(merged.back().hi, i.hi);
    else merged.push_back(i);
  }
  return merged;
}

bool inside(const std::vector<Interval>& set, double angle) {
  for (const Interval& i : set)
    if (angle >= i.lo && angle <= i.hi) return true;
  return false;
}

/// Normal mass of z in [a, b] (Phi(a) = phi_a, Phi(b) = phi_b) where the line angle(z) = a0 +
/// slope (z - z0) lies in `set`. Only an interval that cuts the line's range costs normalCdf calls.
double massOnLine(const std::vector<Interval>& set, double a, double b, double phi_a, double phi_b, double a0,
                  double z0, double slope) {
  if (!(b > a)) return 0.0;
  const double at_a = a0 + slope * (a - z0), at_b = a0 + slope * (b - z0);
  const double low = std::min(at_a, at_b), high = std::max(at_a, at_b);
  double mass = 0.0;
  for (const Interval& i : set) {
    if (high < i.lo || low > i.hi) continue;                 // the line misses it
    if (low >= i.lo && high <= i.hi) return phi_b - phi_a;   // the line lies inside it
    double lo = z0 + (i.lo - a0) / slope, hi = z0 + (i.hi - a0) / slope;  // slope != 0 here
    if (lo > hi) std::swap(lo, hi);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    if (hi > lo) mass += (hi == b ? phi_b : normalCdf(hi)) - (lo == a ? phi_a : normalCdf(lo));
  }
  return mass;
}

/// P(success) over the velocity factor for landing angles `angle[i]` sampled at `z[i]` (NaN: the
/// tool never stopped there, a failure; phi[i] = Phi(z[i])): the piecewise-linear angle through the
/// samples, extended linearly into the tails, against the standard normal, exactly. Next to a NaN
/// sample each half interval takes its nearer sample's outcome.
double velocityMass(const std::vector<double>& z, const std::vector<double>& phi, const std::vector<double>& angle,
                    const std::vector<Interval>& set) {
  const std::size_t n = z.size();
  if (n == 1) return std::isfinite(angle[0]) && inside(set, angle[0]) ? 1.0 : 0.0;
  double mass = 0.0;
  // Pieces: (-span, z0), (z0, z1), ..., (z[n-1], span); the tails continue the outer pieces.
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double za = z[k], zb = z[k + 1], aa = angle[k], ab = angle[k + 1];
    const double from = k == 0 ? -kNormalSpan : za, to = k + 2 == n ? kNormalSpan : zb;
    const double phi_from = k == 0 ? 0.0 : phi[k], phi_to = k + 2 == n ? 1.0 : phi[k + 1];
    if (std::isfinite(aa) && std::isfinite(ab)) {
      mass += massOnLine(set, from, to, phi_from, phi_to, aa, za, (ab - aa) / (zb - za));
    } else {
      const double mid = 0.5 * (za + zb), phi_mid = normalCdf(mid);
      if (std::isfinite(aa)) mass += massOnLine(set, from, mid, phi_from, phi_mid, aa, za, 0.0);
      if (std::isfinite(ab)) mass += massOnLine(set, mid, to, phi_mid, phi_to, ab, zb, 0.0);
    }
  }
  return mass;
}

/// The nodes a cell at finger error `z` (sd units) interpolates between: the three consecutive
/// nodes of `zf` (ascending) centred on the nearest one (fewer when there are fewer), and that one.
struct Window {
  std::size_t first = 0, count = 1, nearest = 0;
};
Window windowAt(const std::vector<double>& zf, double z) {
  Window w;
  const std::size_t n = zf.size();
  for (std::size_t j = 1; j < n; ++j)
    if (std::abs(zf[j] - z) < std::abs(zf[w.nearest] - z)) w.nearest = j;
  w.count = std::min<std::size_t>(3, n);
  w.first = w.nearest == 0 ? 0 : w.nearest - 1;
  if (w.first + w.count > n) w.first = n - w.count;
  return w;
}

/// The landing angles at finger error `z` from the rows sampled at the nodes `zf`: quadratic
/// through the window's three nodes (the angle curves up towards d0, where the grip weakens; a
/// straight line between nodes 1.4 sd apart overstated the successes by 0.02 at a 0.5 mm sd),
/// linear with two. Where a node's angle is NaN the nearest node's is taken.
void interpolateRow(const std::vector<double>& zf, const std::vector<std::vector<double>>& rows, const Window& win,
                    double z, std::vector<double>* row) {
  double w[3];
  for (std::size_t a = 0; a < win.count; ++a) {
    w[a] = 1.0;
    for (std::size_t b = 0; b < win.count; ++b)
      if (b != a) w[a] *= (z - zf[win.first + b]) / (zf[win.first + a] - zf[win.first + b]);
  }
  for (std::size_t i = 0; i < row->size(); ++i) {
    double v = 0.0;
    bool finite = true;
    for (std::size_t a = 0; a < win.count; ++a) {
      finite = finite && std::isfinite(rows[win.first + a][i]);
      v += w[a] * rows[win.first + a][i];
    }
    (*row)[i] = finite ? v : rows[win.nearest][i];
  }
}

/// The finger nodes (sd units, ascending) at which the fingers keep contact (0 < d' < d0). A node
/// that loses the tool cannot be evaluated, yet the angle curves up steeply towards d0 (the grip
/// weakens): one node halfway between the last that keeps contact and d0 samples that curve
/// instead of extrapolating past it.
std::vector<double> contactNodes(std::vector<double> nodes, double d, double d0, double sf) {
  if (sf > 0.0) {
    const double z_contact = (d0 - d) / sf;
    double last = -std::numeric_limits<double>::infinity();
    bool cut = false;
    for (const double z : nodes) {
      if (z < z_contact) last = z;
      else cut = true;
    }
    if (cut && std::isfinite(last)) nodes.push_back(0.5 * (last + z_contact));
    std::sort(nodes.begin(), nodes.end());
  }
  std::vector<double> zf;
  for (const double z : nodes)
    if (d + sf * z > 0.0 && d + sf * z < d0) zf.push_back(z);
  return zf;
}

/// The landing angles of `action` from `theta` at finger error `z` (sd units) and each velocity
/// node of `zv` (NaN: never stopped).
std::vector<double> landingRow(const PivotMdp& mdp, double theta, const PivotCommand& action, double sv, double sf,
                               const std::vector<double>& zv, double z) {
  std::vector<double> row;
  for (const double x : zv) {
    const PivotCommand noisy{action.velocity * std::max(0.0, 1.0 + sv * x), action.finger_distance + sf * z};
    const Transition t = mdp.evaluate(theta, noisy);
    row.push_back(t.stopped() && std::isfinite(t.final_angle) ? t.final_angle : std::numeric_limits<double>::quiet_NaN());
  }
  return row;
}

/// A cell of the finger error's range, integrated by its midpoint.
struct FingerCell {
  double mass, mid;
  Window window;
  bool done;
};

/// The range (z_lo, z_hi) cut at the nodes of `zf` inside it, each piece into kFingerCells cells;
/// `pending` gets their total mass.
std::vector<FingerCell> fingerCells(const std::vector<double>& zf, double z_lo, double z_hi, double* pending) {
  std::vector<double> breaks{z_lo};
  for (const double z : zf)
    if (z > z_lo && z < z_hi) breaks.push_back(z);
  breaks.push_back(z_hi);
  std::vector<FingerCell> cells;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double step = (breaks[k + 1] - breaks[k]) / kFingerCells;
    double phi_a = normalCdf(breaks[k]);  // each boundary's mass below it, once
    for (int c = 0; c < kFingerCells; ++c) {
      const double a = breaks[k] + c * step, b = a + step, mid = 0.5 * (a + b), phi_b = normalCdf(b);
      cells.push_back({phi_b - phi_a, mid, windowAt(zf, mid), false});
      *pending += cells.back().mass;
      phi_a = phi_b;
    }
  }
  return cells;
}

/// The indices of `zf` from the centre out (the heaviest first).
std::vector<std::size_t> centreOut(const std::vector<double>& zf) {
  std::vector<std::size_t> order(zf.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(zf[a]) < std::abs(zf[b]); });
  return order;
}

bool windowEvaluated(const std::vector<std::vector<double>>& rows, const Window& window) {
  bool ready = true;
  for (std::size_t a = 0; a < window.count; ++a) ready = ready && !rows[window.first + a].empty();
  return ready;
}
}  // namespace

double successProbability(const PivotMdp& mdp, double theta, const PivotCommand& action, const GoalRegion& goal,
                          int budget, const StepsToGoal& rest, const NoiseModel& noise, double at_least) {
  const double d0 = mdp.model().tool.d0, d = action.finger_distance;
  const std::vector<Interval> set = successAngles(mdp, goal, budget, rest);
  const std::vector<double>& zv = noise.velocityNodes();
  const double sv = noise.velocitySigma(), sf = noise.fingerSigma();
  const std::vector<double> zf = contactNodes(noise.fingerNodes(), d, d0, sf);
  if (zf.empty()) return 0.0;
  // rows[j][i]: the landing angle at finger node j and velocity node i (NaN: never stopped),
  // evaluated on demand.
  std::vector<std::vector<double>> rows(zf.size());
  std::vector<double> phi_v;
  for (const double z : zv) phi_v.push_back(normalCdf(z));
  if (sf == 0.0) {
    rows[0] = landingRow(mdp, theta, action, sv, sf, zv, zf[0]);
    return std::min(1.0, velocityMass(zv, phi_v, rows[0], set));
  }

  // The finger error keeps contact for z in (-d / sf, (d0 - d) / sf): cut into cells between the
  // nodes (and in the tails), each integrated by its midpoint with the angles interpolated
  // between the nearest nodes (interpolateRow; extrapolated beyond the outer ones).
  const double z_lo = std::max(-kNormalSpan, -d / sf), z_hi = std::min(kNormalSpan, (d0 - d) / sf);
  double pending = 0.0;  // the mass of the cells not integrated yet
  std::vector<FingerCell> cells = fingerCells(zf, z_lo, z_hi, &pending);
  // The rows are evaluated from the centre out (the heaviest first); each cell is integrated as
  // soon as its window is. With `at_least`, a candidate stops once even full success of every
  // cell still pending could not lift it there: usually after the central three rows.
  double p = 0.0;
  std::vector<double> row(zv.size());
  for (const std::size_t j : centreOut(zf)) {
    rows[j] = landingRow(mdp, theta, action, sv, sf, zv, zf[j]);
    for (FingerCell& c : cells) {
      if (c.done || !windowEvaluated(rows, c.window)) continue;
      interpolateRow(zf, rows, c.window, c.mid, &row);
      p += c.mass * velocityMass(zv, phi_v, row, set);
      pending -= c.mass;
      c.done = true;
    }
    if (at_least > 0.0 && p + pending < at_least - 1e-12) return std::min(1.0, p + pending);  // cannot reach it
  }
  return std::min(1.0, p);
}

}  // namespace baxter_pivoting
