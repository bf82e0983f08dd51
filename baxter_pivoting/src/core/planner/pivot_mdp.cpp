// The discretised pivoting problem: grids, one transition per (state, action), Eq. 9.
#include "baxter_pivoting/planner/pivot_mdp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

}  // namespace

UniformGrid::UniformGrid(const GridSpec& spec, const std::string& name) : spec_(spec) {
  if (!std::isfinite(spec.min) || !std::isfinite(spec.max) || !std::isfinite(spec.step))
    fail(name + ": min, max and step must be finite");
  if (!(spec.step > 0.0)) fail(name + "/step must be > 0 (got " + formatNumber(spec.step) + ")");
  if (spec.max < spec.min) fail(name + "/max (" + formatNumber(spec.max) + ") must be >= min (" + formatNumber(spec.min) + ")");
  const double intervals = (spec.max - spec.min) / spec.step;
  if (intervals > 1e7) fail(name + ": more than 1e7 values");
  // Rounded, not floored: 1.75 / 0.05 is 34.999999... in binary.
  count_ = static_cast<std::size_t>(std::llround(std::floor(intervals + 1e-9))) + 1;
}

int UniformGrid::nearest(double x) const {
  if (!std::isfinite(x) || count_ == 0) return -1;
  const double i = std::round((x - spec_.min) / spec_.step);
  if (i < 0.0) return (x >= spec_.min - 0.5 * spec_.step) ? 0 : -1;
  if (i > static_cast<double>(count_ - 1)) return (x <= max() + 0.5 * spec_.step) ? static_cast<int>(count_ - 1) : -1;
  return static_cast<int>(i);
}

void MdpConfig::validate(const ToolParameters& tool) const {
  UniformGrid s(states, "states");
  UniformGrid v(velocities, "velocities");
  if (s.size() < 1) fail("states: empty grid");
  if (finger_distances.empty()) fail("finger_distances must not be empty");
  for (double d : finger_distances) {
    if (!std::isfinite(d) || d <= 0.0) fail("finger_distances: every distance must be > 0 (got " + formatNumber(d) + ")");
    if (d >= tool.d0)
      fail("finger_distances: " + formatNumber(d) + " m does not touch the tool (d0 = " + formatNumber(tool.d0) + " m)");
  }
  if (!std::isfinite(tolerance) || tolerance <= 0.0) fail("tolerance must be > 0 (got " + formatNumber(tolerance) + ")");
  try {
    stop.validate();
  } catch (const std::invalid_argument& e) {
    fail(std::string("release/stop_deceleration: ") + e.what());
  }
  if (!(integration.max_step > 0.0) || !std::isfinite(integration.max_step))
    fail("integration/max_step must be > 0 (got " + formatNumber(integration.max_step) + ")");
  if (!(integration.relative_step > 0.0) || !std::isfinite(integration.relative_step))
    fail("integration/relative_step must be > 0 (got " + formatNumber(integration.relative_step) + ")");
  if (!(integration.max_time > 0.0) || !std::isfinite(integration.max_time))
    fail("integration/max_time must be > 0 (got " + formatNumber(integration.max_time) + ")");
}

ActionGrid::ActionGrid(const UniformGrid& velocities, const std::vector<double>& finger_distances)
    : velocities_(velocities), distances_(finger_distances) {}

PivotMdp::PivotMdp(const MdpConfig& config, const PivotModel<double>& model)
    : config_(config),
      model_(model),
      states_(config.states, "states"),
      actions_(UniformGrid(config.velocities, "velocities"), config.finger_distances) {
  config_.validate(model.tool);
  model_.validate();
  config_.integration.record_trajectory = false;
}

Transition PivotMdp::evaluate(double theta, const PivotCommand& action) const {
  Transition t;
  const RotationResult<double> r = simulateRelease(model_, theta, action.velocity, action.finger_distance,
                                                   config_.stopAt(theta, action.velocity), config_.integration);
  t.outcome = r.outcome;
  t.final_angle = r.final_angle;
  t.stop_time = static_cast<float>(r.stop_time);
  t.next_state = t.stopped() ? states_.nearest(r.final_angle) : -1;
  return t;
}

namespace {
/// An action the arm cannot deliver from `theta` (the configured envelope) is no action there.
bool beyondEnvelope(const PivotMdp& mdp, double theta, double velocity) {
  return !mdp.config().envelope.allows(theta, velocity);
}

std::size_t firstNonNegative(const UniformGrid& v) {
  std::size_t i = 0;
  while (i < v.size() && v.value(i) < 0.0) ++i;
  return i;
}
}  // namespace

Transition TransitionTable::notComputed() {
  Transition t;
  t.final_angle = std::numeric_limits<double>::quiet_NaN();
  t.outcome = PivotOutcome::kTimeout;
  t.next_state = -1;
  return t;
}

std::size_t TransitionTable::extend(const PivotMdp& mdp, double theta, std::size_t id, double limit, Frontier* f,
                                    Transition* row) {
  const ActionGrid& actions = mdp.actions();
  const UniformGrid& v = actions.velocities();
  const std::size_t nd = actions.fingerDistances().size();
  const std::size_t first = firstNonNegative(v);
  const double lo = mdp.states().min() - 0.5 * mdp.states().step();
  const double hi = mdp.states().max() + 0.5 * mdp.states().step();
  std::size_t simulations = 0;
  auto failRest = [&](long from, long end, long inc, double sign) {
    for (long iv = from; iv != end; iv += inc) {
      Transition& t = row[static_cast<std::size_t>(iv) * nd + id];
      t = notComputed();
      t.final_angle = sign * std::numeric_limits<double>::infinity();
    }
  };
  if (!f->negatives_done) {
    // Negative velocities (only when configured) are filled whole, walking away from zero.
    for (long iv = static_cast<long>(first) - 1; iv >= 0; --iv) {
      Transition& t = row[static_cast<std::size_t>(iv) * nd + id];
      if (beyondEnvelope(mdp, theta, v.value(static_cast<std::size_t>(iv)))) {
        failRest(iv, -1, -1, -1.0);  // every faster one is beyond it too
        break;
      }
      t = mdp.evaluate(theta, actions[static_cast<std::size_t>(iv) * nd + id]);
      ++simulations;
      if (t.final_angle < lo) {  // NaN compares false: only a position past the start end counts
        failRest(iv - 1, -1, -1, -1.0);
        break;
      }
    }
    f->negatives_done = true;
  }
  while (!f->done && !(f->reach > limit)) {
    const std::size_t iv = first + f->next;
    if (iv >= v.size()) {
      f->done = true;
      break;
    }
    Transition& t = row[iv * nd + id];
    if (beyondEnvelope(mdp, theta, v.value(iv))) {
      failRest(static_cast<long>(iv), static_cast<long>(v.size()), 1, 1.0);  // and every faster one
      f->done = true;
      break;
    }
    t = mdp.evaluate(theta, actions[iv * nd + id]);
    ++simulations;
    ++f->next;
    // A kTimeout's final_angle is where the tool was at the time limit: a lower bound of where
    // it stops, so the monotonicity argument holds for it too.
    if (t.final_angle > hi) {
      failRest(static_cast<long>(iv) + 1, static_cast<long>(v.size()), 1, 1.0);
      f->done = true;
      break;
    }
    if (std::isfinite(t.final_angle)) f->reach = t.final_angle;
  }
  return simulations;
}

TransitionTable::TransitionTable(const PivotMdp& mdp, bool lazy)
    : mdp_(&mdp),
      states_(mdp.states().size()),
      actions_(mdp.actions().size()),
      first_nonneg_(firstNonNegative(mdp.actions().velocities())),
      table_(states_ * actions_, notComputed()),
      frontiers_(states_ * mdp.actions().fingerDistances().size()) {
  if (!lazy) ensureAll();
}

TransitionTable::TransitionTable(const PivotMdp& mdp) : TransitionTable(mdp, false) {}

void TransitionTable::ensure(std::size_t s, double limit) { ensureRows(s, s + 1, limit, 1); }

void TransitionTable::ensureRows(std::size_t first, std::size_t last, double limit, unsigned threads) {
  last = std::min(last, states_);
  if (first >= last) return;
  const std::size_t nd = mdp_->actions().fingerDistances().size(), pairs = (last - first) * nd;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, pairs));
  // Each (state, finger distance) pair owns its frontier and its entries of the table: the pairs
  // can be filled in any order and on any thread. Interleaved, so that every thread gets rows
  // near the goal (the long ones) and rows far from it.
  auto fill = [&](unsigned k, std::size_t* count) {
    for (std::size_t p = k; p < pairs; p += threads) {
      const std::size_t s = first + p / nd, id = p % nd;
      *count += extend(*mdp_, mdp_->states().value(s), id, limit, &frontiers_[s * nd + id], &table_[s * actions_]);
    }
  };
  std::vector<std::size_t> counts(threads, 0);
  std::vector<std::thread> workers;
  for (unsigned k = 1; k < threads; ++k) workers.emplace_back(fill, k, &counts[k]);
  fill(0, &counts[0]);
  for (std::thread& w : workers) w.join();
  for (const std::size_t c : counts) simulations_ += c;
}

void TransitionTable::ensureAll() { ensureRows(0, states_, std::numeric_limits<double>::infinity()); }

void TransitionTable::ensureForGoal(double goal_upper_angle) {
  if (!forwardOnly()) return ensureAll();
  std::size_t rows = 0;
  while (rows < states_ && mdp_->states().value(rows) <= goal_upper_angle + 1e-9) ++rows;
  ensureRows(0, rows, limitFor(goal_upper_angle));
}

double TransitionTable::limitFor(double goal_upper_angle) const {
  const UniformGrid& g = mdp_->states();
  const double top = std::floor((goal_upper_angle - g.min()) / g.step() + 1e-9);
  if (top < 0.0) return g.min() - 0.5 * g.step();
  return std::min(g.value(static_cast<std::size_t>(std::min(top, static_cast<double>(g.size() - 1)))), g.max()) +
         0.5 * g.step();
}

std::vector<Transition> TransitionTable::row(const PivotMdp& mdp, double theta, double limit) {
  std::vector<Transition> out(mdp.actions().size(), notComputed());
  for (std::size_t id = 0; id < mdp.actions().fingerDistances().size(); ++id) {
    Frontier f;
    extend(mdp, theta, id, limit, &f, out.data());
  }
  return out;
}

}  // namespace baxter_pivoting
