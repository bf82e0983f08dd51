// The planner's public entry: request validation, caches (table per model, policy per goal,
// answer per request), the Coulomb bound and the dispatch to the solvers; the answers themselves
// are in pivot_planner_answers.cpp.
#include "baxter_pivoting/planner/pivot_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
// The tolerance on "inside the state range" and "is a grid value": rounding of YAML decimals.
constexpr double kAngleSlack = 1e-9;
constexpr std::size_t kMaxCachedAnswers = 4096;

/// Why the request's angles, tolerance or step budget cannot be planned for ("" when they can),
/// on a state grid over [lo, hi].
std::string anglesProblem(const PlanRequest& request, double lo, double hi, double configured_tolerance) {
  const std::string range = "[" + formatNumber(lo) + ", " + formatNumber(hi) + "] rad";
  if (!std::isfinite(request.current_angle)) return "current_angle must be finite (got " + formatNumber(request.current_angle) + ")";
  if (!std::isfinite(request.target_angle)) return "target_angle must be finite (got " + formatNumber(request.target_angle) + ")";
  // The tool may be anywhere a pivot left it, also beyond the grid (a downward pivot that overshot
  // its lowest state): the first step is predicted exactly from there, the rest of the plan from
  // where it lands. Refusing it would leave every later goal stuck until someone moved the tool.
  if (std::abs(request.current_angle) > M_PI)
    return "current_angle must satisfy |x| <= pi rad (got " + formatNumber(request.current_angle) + ")";
  if (request.target_angle < lo - kAngleSlack || request.target_angle > hi + kAngleSlack)
    return "target_angle " + formatNumber(request.target_angle) + " rad is outside the state range " + range;
  if (!std::isfinite(request.tolerance) || request.tolerance < 0.0)
    return "tolerance must be >= 0 (got " + formatNumber(request.tolerance) + "; 0 = the configured " + formatNumber(configured_tolerance) + ")";
  if (request.tolerance > hi - lo)
    return "tolerance " + formatNumber(request.tolerance) + " rad is wider than the state range " + range;
  if (request.max_steps < 0)
    return "max_steps must be >= 0 (got " + formatNumber(request.max_steps) + "; 0 = any number of steps)";
  return "";
}

/// The request's gravity into `gravity` when it gives one (else `gravity` is left as it is); why
/// it is invalid, or "".
std::string requestedGravity(const PlanRequest& request, InPlaneGravity* gravity) {
  // A direction is an angle: beyond one turn either way it is garbage, not a direction (NaN
  // passes here: it is refused below when a gravity is given, and unused otherwise).
  if (std::abs(request.gravity_direction) > 2.0 * M_PI)
    return "gravity_direction must satisfy |x| <= 2 pi rad (got " + formatNumber(request.gravity_direction) + ")";
  if (std::isnan(request.gravity)) return "";
  *gravity = {request.gravity, request.gravity_direction};
  try {
    gravity->validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// Why `explore_away_from` holds something other than finger distances in [0, d0) ("" if it does not).
std::string explorationProblem(const std::vector<double>& explore_away_from, double d0) {
  for (double d : explore_away_from) {
    if (!std::isfinite(d)) return "explore_away_from must hold finite finger distances (got " + formatNumber(d) + ")";
    if (d < 0.0 || d >= d0)
      return "explore_away_from entries must be finger distances in [0, d0 = " + formatNumber(d0) + ") m (got " +
             formatNumber(d) + ")";
  }
  return "";
}
}  // namespace

PlanAnswer failedPlan(const std::string& message) {
  PlanAnswer a;
  a.success = false;
  a.message = message;
  return a;
}

void PlannerConfig::validate(const ToolParameters& tool) const {
  mdp.validate(tool);
  q_learning.validate();
  noise.validate();
  gravity.validate();
  if (method != "dp" && method != "q_learning") throw std::invalid_argument("method must be dp or q_learning (got '" + method + "')");
  if (max_cached_models < 1) throw std::invalid_argument("max_cached_models must be >= 1");
}

PivotPlanner::PivotPlanner(const PlannerConfig& config, const ToolParameters& tool,
                           const FrictionParameters<double>& friction)
    : config_(config), tool_(tool), friction_(friction), noise_(config.noise) {
  ramp_grip_ = config_.mdp.stop.grip_distance;
  tool_.validate();
  config_.validate(tool_);
  friction_.validate();
}

void PivotPlanner::setRampSlip(bool on) {
  const double grip = on ? ramp_grip_ : 0.0;
  if (grip == config_.mdp.stop.grip_distance) return;
  config_.mdp.stop.grip_distance = grip;
  models_.clear();
  model_use_.clear();
  answers_.clear();
}

void PivotPlanner::setCoulombBound(bool on, double xi) {
  on = on && config_.coulomb_bound;
  if (!on || !std::isfinite(xi) || xi < 0.0) xi = 0.0;
  if (on == coulomb_bound_ && xi == coulomb_xi_) return;
  coulomb_bound_ = on;
  coulomb_xi_ = xi;
  models_.clear();
  model_use_.clear();
  answers_.clear();
}

void PivotPlanner::setFriction(const FrictionParameters<double>& friction) {
  friction.validate();
  if (friction.mu == friction_.mu && friction.xi == friction_.xi && friction.gamma == friction_.gamma) return;
  friction_ = friction;
  models_.clear();
  model_use_.clear();
  answers_.clear();
}

PivotPlanner::ModelCache& PivotPlanner::model(const InPlaneGravity& gravity) {
  const auto key = std::make_pair(gravity.g_p, gravity.g_p == 0.0 ? 0.0 : gravity.direction);
  auto it = models_.find(key);
  if (it != models_.end()) {
    model_use_.remove(key);
    model_use_.push_back(key);
    return *it->second;
  }
  if (models_.size() >= config_.max_cached_models) {
    // Dropping a table drops its policies; cached answers for it would still be right, but
    // keeping them unbounded is not worth it.
    models_.erase(model_use_.front());
    model_use_.pop_front();
    answers_.clear();
  }
  PivotModel<double> m;
  m.tool = tool_;
  m.friction = friction_;
  m.gravity = {key.first, key.second};
  auto cache = std::make_unique<ModelCache>(config_.mdp, m);
  for (std::size_t a = 0; a < cache->mdp.actions().size(); ++a)
    cache->keeps.push_back(keepsTheTool(cache->mdp.actions()[a].finger_distance));
  if (coulomb_bound_) {
    PivotModel<double> coulomb = m;
    coulomb.friction.mu = std::min(kCoulombOnlyMu, friction_.mu);
    if (coulomb_xi_ > 0.0) {
      // The static coefficient keeps its ratio to xi (equal unless configured).
      coulomb.friction.gamma = friction_.gamma * coulomb_xi_ / friction_.xi;
      coulomb.friction.xi = coulomb_xi_;
    }
    cache->coulomb = std::make_unique<PivotMdp>(config_.mdp, coulomb);
  }
  ++stats_.tables_built;
  ModelCache& ref = *cache;
  models_.emplace(key, std::move(cache));
  model_use_.push_back(key);
  return ref;
}

PlanAnswer PivotPlanner::plan(const PlanRequest& request) {
  const UniformGrid states(config_.mdp.states, "states");
  const std::string angles = anglesProblem(request, states.min(), states.max(), config_.mdp.tolerance);
  if (!angles.empty()) return failedPlan(angles);
  const std::string method = request.method.empty() ? config_.method : request.method;
  if (method != "dp" && method != "q_learning") return failedPlan("unknown method '" + request.method + "' (dp | q_learning)");
  InPlaneGravity gravity = config_.gravity;
  const std::string gravity_problem = requestedGravity(request, &gravity);
  if (!gravity_problem.empty()) return failedPlan(gravity_problem);
  const GoalRegion goal{request.target_angle, request.tolerance > 0.0 ? request.tolerance : config_.mdp.tolerance};
  const std::string explore = explorationProblem(request.explore_away_from, tool_.d0);
  if (!explore.empty()) return failedPlan(explore);
  double only_distance = std::numeric_limits<double>::quiet_NaN();
  if (!request.explore_away_from.empty()) {
    if (method != "dp") return failedPlan("explore_away_from is supported by method dp only (got " + method + ")");
    only_distance = probeDistance(request.explore_away_from);
  }

  // NaN never compares equal: key "any distance" as -1.
  const AnswerKey key{method, request.current_angle, goal.target, goal.tolerance, gravity.g_p,
                      gravity.g_p == 0.0 ? 0.0 : gravity.direction, std::isnan(only_distance) ? -1.0 : only_distance,
                      request.closest_if_unreachable,
                      config_.noise.keep_tool_first || coulomb_bound_ ? request.max_steps : 0};
  const auto cached = answers_.find(key);
  if (cached != answers_.end()) {
    ++stats_.answer_cache_hits;
    return cached->second;
  }
  PlanAnswer answer;
  try {
    answer = solve(method, request.current_angle, goal, gravity, only_distance, request.closest_if_unreachable,
                   request.max_steps);
  } catch (const std::exception& e) {  // a model that cannot be built (should not happen after validation)
    return failedPlan(std::string("planning failed: ") + e.what());
  }
  // Measured angles rarely repeat exactly: bound the cache instead of letting it grow.
  if (answers_.size() >= kMaxCachedAnswers) answers_.clear();
  answers_.emplace(key, answer);
  return answer;
}

double PivotPlanner::probeDistance(const std::vector<double>& tried) const {
  // The probe is the distance farthest from those tried among the ones that keep the tool (the
  // widest grip is the likeliest to lose it); all of them if none does.
  std::vector<double> safe;
  for (double d : config_.mdp.finger_distances)
    if (noise_.contactLoss(tool_.d0 - d) <= config_.noise.max_probe_contact_loss) safe.push_back(d);
  return farthestFingerDistance(safe.empty() ? config_.mdp.finger_distances : safe, tried);
}

PlanAnswer PivotPlanner::solve(const std::string& method, double current, const GoalRegion& goal,
                               const InPlaneGravity& gravity, double only_distance, bool closest, int max_steps) {
  ModelCache& m = model(gravity);
  if (goal.contains(current)) {
    // Nothing to do: report the firmest grip holding the tool where it is.
    const PivotCommand hold{0.0, config_.mdp.finger_distances.front()};
    PlanAnswer a = answerFor(m, current, m.mdp.evaluate(current, hold), hold, 0, 1.0);
    a.message = "already within tolerance of the target";
    return a;
  }
  return method == "dp" ? planDp(m, current, goal, only_distance, closest, max_steps)
                        : planQLearning(m, current, goal, closest);
}

double PivotPlanner::successMargin(const ModelCache& m, double angle, const GoalRegion& goal, int budget,
                                   const StepsToGoal& steps) const {
  // Inside the goal: the distance to its edges.
  double margin = goal.contains(angle) ? goal.tolerance - std::abs(angle - goal.target) : -1e300;
  if (budget > 1) {
    // Or inside the run of grid states from which the rest of the plan is short enough.
    const UniformGrid& g = m.mdp.states();
    const int j = g.nearest(angle);
    auto good = [&](int i) {
      return i >= 0 && i < static_cast<int>(g.size()) && steps.steps[i] != kUnreachable && steps.steps[i] <= budget - 1;
    };
    if (good(j)) {
      int lo = j, hi = j;
      while (good(lo - 1)) --lo;
      while (good(hi + 1)) ++hi;
      const double left = g.value(lo) - 0.5 * g.step(), right = g.value(hi) + 0.5 * g.step();
      margin = std::max(margin, std::min(angle - left, right - angle));
    }
  }
  return margin;
}

std::vector<Transition> PivotPlanner::rowFrom(const ModelCache& m, double current, double limit) const {
  const int s = m.mdp.states().nearest(current);
  if (s >= 0 && std::abs(m.mdp.states().value(static_cast<std::size_t>(s)) - current) <= kAngleSlack) {
    std::vector<Transition> row(m.table.actions());
    for (std::size_t a = 0; a < row.size(); ++a) row[a] = m.table.at(static_cast<std::size_t>(s), a);
    return row;
  }
  return TransitionTable::row(m.mdp, current, limit);  // off the grid: the first step stays exact
}

std::vector<bool> PivotPlanner::withinCoulombBound(const ModelCache& m, double current,
                                                   std::vector<double>* landings, bool apply) const {
  const std::size_t n = m.mdp.actions().size();
  if (landings) landings->clear();
  if (!m.coulomb || !apply) return std::vector<bool>(n, true);
  if (landings) landings->assign(n, current);
  // The Coulomb-only landing must stay inside the state grid widened by coulomb_bound_margin (0 by
  // default: where the next plan can start) and the tool must stop; from beyond
  // that (a landing further than predicted) it may not go further out than it is. With the
  // fingers 2 sd (noise finger_sigma) wider than commanded: with no viscous friction the travel
  // goes as 1 / (d0 - d), and at the widest grips the finger error is most of the squeeze (a
  // downward pivot at 18.7 mm, predicted to 1.14 rad with the Coulomb-only xi, turned the tool
  // 3.4 rad, to -1.35). The estimator measures 1 rad beyond the grid either way
  // (limits/angle_margin), which covers the velocity noise (+5 % velocity: +10 % travel).
  const double wider = 2.0 * noise_.fingerSigma();
  const UniformGrid& g = m.mdp.states();
  const double margin = config_.coulomb_bound_margin;
  const double lo = std::min(g.min() - margin, current), hi = std::max(g.max() + margin, current);
  std::vector<bool> within(n);
  for (std::size_t a = 0; a < n; ++a) {
    const PivotCommand& action = m.mdp.actions()[a];
    if (action.velocity == 0.0) {
      within[a] = false;  // a first step that teaches nothing (the rest of the plan is free)
      continue;
    }
    if (action.finger_distance + wider >= tool_.d0) {
      within[a] = false;  // may lose the tool; with no viscous friction nothing bounds its travel
      continue;
    }
    const Transition t = m.coulomb->evaluate(current, PivotCommand{action.velocity, action.finger_distance + wider});
    if (landings) (*landings)[a] = m.coulomb->evaluate(current, action).final_angle;
    within[a] = t.stopped() && t.final_angle >= lo - kAngleSlack && t.final_angle <= hi + kAngleSlack;
  }
  return within;
}

}  // namespace baxter_pivoting
