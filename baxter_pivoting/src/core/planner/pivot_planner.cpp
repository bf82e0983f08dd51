// The planner's public entry: request validation, caches (table per model, policy per goal,
// answer per request) and the choice of the action to return.
#include "baxter_pivoting/planner/pivot_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
PlanAnswer failure(const std::string& message) {
  PlanAnswer a;
  a.success = false;
  a.message = message;
  return a;
}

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
  if (!angles.empty()) return failure(angles);
  const std::string method = request.method.empty() ? config_.method : request.method;
  if (method != "dp" && method != "q_learning") return failure("unknown method '" + request.method + "' (dp | q_learning)");
  InPlaneGravity gravity = config_.gravity;
  const std::string gravity_problem = requestedGravity(request, &gravity);
  if (!gravity_problem.empty()) return failure(gravity_problem);
  const GoalRegion goal{request.target_angle, request.tolerance > 0.0 ? request.tolerance : config_.mdp.tolerance};
  const std::string explore = explorationProblem(request.explore_away_from, tool_.d0);
  if (!explore.empty()) return failure(explore);
  double only_distance = std::numeric_limits<double>::quiet_NaN();
  if (!request.explore_away_from.empty()) {
    if (method != "dp") return failure("explore_away_from is supported by method dp only (got " + method + ")");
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
    return failure(std::string("planning failed: ") + e.what());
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

namespace {
/// The fewest steps to the goal by the plan `steps` over the first steps of `row` that `usable`
/// admits (kUnreachable if none reaches it).
template <typename Usable>
int fewestSteps(const std::vector<Transition>& row, const StepsToGoal& steps, const GoalRegion& goal, Usable usable) {
  int best = kUnreachable;
  for (std::size_t a = 0; a < row.size(); ++a) {
    if (!usable(a)) continue;
    const int k = steps.via(row[a], goal);
    if (k != kUnreachable && (best == kUnreachable || k < best)) best = k;
  }
  return best;
}

using PolicyCache = std::map<std::pair<double, double>, StepsToGoal>;

/// The shortest plans by the actions that keep the tool, solved on first use.
const StepsToGoal& keepingPolicy(PolicyCache& cache, const std::pair<double, double>& key, const TransitionTable& table,
                                 const GoalRegion& goal, const std::vector<bool>& keeps) {
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, solveShortestPath(table, goal, keeps)).first;
  return it->second;
}

struct DpChoice {
  std::size_t action;
  double probability;
};

/// Among `candidates` (margin, action), deepest first: the most likely to succeed under the
/// noise, then the deepest margin, then the lowest index. An action likelier than
/// max_contact_loss to lose the tool wins only when every candidate is. `none` when empty.
DpChoice likeliestAction(const PivotMdp& mdp, const std::vector<bool>& keeps, const NoiseModel& noise, double current,
                         const GoalRegion& goal, int budget, const StepsToGoal& plan,
                         const std::vector<std::pair<double, std::size_t>>& candidates, std::size_t none) {
  std::size_t chosen = none;
  double chosen_p = -1.0, chosen_margin = 0.0;
  bool chosen_safe = false;
  for (const auto& [margin, a] : candidates) {
    const PivotCommand& action = mdp.actions()[a];
    const bool safe = keeps[a];
    if (chosen_safe && !safe) continue;
    const bool safer = safe && !chosen_safe;
    // Once one candidate is chosen, a weaker one stops after a few noise samples (at_least).
    const double p = successProbability(mdp, current, action, goal, budget, plan, noise, safer ? 0.0 : chosen_p);
    const bool better = safer || p > chosen_p + 1e-12 ||
                        (std::abs(p - chosen_p) <= 1e-12 && (margin > chosen_margin || (margin == chosen_margin && a < chosen)));
    if (better) {
      chosen = a;
      chosen_p = p;
      chosen_margin = margin;
      chosen_safe = safe;
    }
  }
  return {chosen, chosen_p};
}

/// The DP answer's message: a plan of `steps` steps, `shortest` without the keep-the-tool rule.
std::string dpMessage(int steps, int shortest, double only_distance) {
  std::string message;
  if (steps == 1)
    message = "reaches the target in one step";
  else if (shortest < steps)
    message = "first of " + formatNumber(steps) + " steps by grips that keep the tool (" + formatNumber(shortest) +
              " by a grip likelier than noise/max_contact_loss to lose it)";
  else
    message = "first of " + formatNumber(steps) + " steps: the target is not reachable in one";
  if (!std::isnan(only_distance)) message += " (finger distance " + formatNumber(only_distance) + " m, for identification)";
  return message;
}
}  // namespace

PlanAnswer PivotPlanner::planDp(ModelCache& m, double current, const GoalRegion& goal, double only_distance,
                                bool closest, int max_steps) {
  // Turning forwards only, nothing beyond the grid state just above the goal can lead into it:
  // compute the table only that far (the rows of the states up to the goal).
  const double upper = goal.target + goal.tolerance;
  const double limit = m.table.forwardOnly() ? m.table.limitFor(upper) : std::numeric_limits<double>::infinity();
  const auto policy_key = std::make_pair(goal.target, goal.tolerance);
  auto it = m.dp.find(policy_key);
  if (it == m.dp.end()) {
    m.table.ensureForGoal(upper);
    it = m.dp.emplace(policy_key, solveShortestPath(m.table, goal)).first;
    ++stats_.dp_solves;
  }
  const StepsToGoal& steps = it->second;
  const std::vector<Transition> row = rowFrom(m, current, limit);
  // Identification restricts the first step's finger distance (the rest of the plan is free).
  const bool restricted = !std::isnan(only_distance);
  // A guess's first step stays measurable under the Coulomb-only model (setCoulombBound), for the
  // attempts that follow it: a one-shot request (max_steps 1, Fig. 7's one attempt) has none, and
  // the bound would only forbid the one pivot it may take.
  const bool bound = m.coulomb && max_steps != 1;
  std::vector<double> coulomb_landings;
  const std::vector<bool> bounded = withinCoulombBound(m, current, &coulomb_landings, bound);
  auto allowed = [&](std::size_t a) {
    return bounded[a] && (!restricted || m.mdp.actions()[a].finger_distance == only_distance);
  };
  const int shortest = fewestSteps(row, steps, goal, allowed);
  if (shortest == kUnreachable) {
    std::string why = unreachableMessage(m, current, goal);
    if (restricted) why += " when the first step must use the finger distance " + formatNumber(only_distance) + " m";
    if (bound) why += " by a first step that stays inside the state grid with no viscous friction";
    PlanAnswer a = unreachableAnswer(m, current, goal, row, only_distance, closest, why, bounded, coulomb_landings);
    a.coulomb_bounded = a.success && bound;
    return a;
  }
  // A plan whose every grip keeps the tool (noise/max_contact_loss) comes before a shorter one that
  // risks it, when it fits max_steps: a lost tool ends the task (and on the robot falls), one step
  // more does not. A finger offset the configuration does not know makes the widest grips far
  // riskier than modelled (a world 0.2 mm wider lost the tool in 2 of 3 downward pivots at
  // 18.7 mm). Otherwise the shortest plan goes, the safest of its equally short actions first.
  const std::vector<bool>& keeps = m.keeps;
  int best_keeping = kUnreachable;
  const StepsToGoal* keeping = nullptr;
  if (config_.noise.keep_tool_first && (max_steps <= 0 || shortest < max_steps)) {
    keeping = &keepingPolicy(m.dp_keeping, policy_key, m.table, goal, keeps);
    best_keeping = fewestSteps(row, *keeping, goal, [&](std::size_t a) { return allowed(a) && keeps[a]; });
  }
  const bool keep_the_tool = best_keeping != kUnreachable && (max_steps <= 0 || best_keeping <= max_steps);
  const int best = keep_the_tool ? best_keeping : shortest;
  const StepsToGoal& plan = keep_the_tool ? *keeping : steps;
  auto candidate = [&](std::size_t a) { return allowed(a) && (!keep_the_tool || keeps[a]) && plan.via(row[a], goal) == best; };
  // Candidates are tried deepest first (their prediction inside the region where they succeed),
  // so that a likely winner comes early (the result does not depend on the order).
  std::vector<std::pair<double, std::size_t>> candidates;  // (margin, action)
  for (std::size_t a = 0; a < row.size(); ++a)
    if (candidate(a)) candidates.emplace_back(successMargin(m, row[a].final_angle, goal, best, plan), a);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  const DpChoice choice = likeliestAction(m.mdp, keeps, noise_, current, goal, best, plan, candidates, row.size());
  PlanAnswer answer = answerFor(m, current, row[choice.action], m.mdp.actions()[choice.action], best, choice.probability);
  answer.message = dpMessage(best, shortest, only_distance);
  answer.coulomb_bounded = bound;
  return answer;
}

PlanAnswer PivotPlanner::planQLearning(ModelCache& m, double current, const GoalRegion& goal, bool closest) {
  // Q-learning's episodes start on the grid: from beyond it, at its nearest edge (the answer's
  // prediction below is still the exact one from `current`).
  const UniformGrid& grid = m.mdp.states();
  const std::size_t start = static_cast<std::size_t>(grid.nearest(std::clamp(current, grid.min(), grid.max())));
  const auto key = std::make_tuple(goal.target, goal.tolerance, start);
  auto it = m.q.find(key);
  if (it == m.q.end()) {
    m.table.ensureAll();  // exploration may try any action
    QLearner learner(m.table, goal, static_cast<int>(start), config_.q_learning);
    for (int e = 0; e < config_.q_learning.max_episodes; ++e) learner.runEpisode();
    ++stats_.q_trainings;
    it = m.q.emplace(key, QPolicy{learner.greedyAction(start), learner.greedyStepsToGoal(), learner.episodes()}).first;
  }
  const QPolicy& policy = it->second;
  const int steps = policy.steps.steps[start];
  if (steps == kUnreachable) {
    // Unreachable for DP too? Then say so; otherwise Q-learning is under-trained.
    const StepsToGoal exact = solveShortestPath(m.table, goal);
    if (exact.steps[start] == kUnreachable) {
      std::vector<double> coulomb_landings;
      const std::vector<bool> bounded = withinCoulombBound(m, current, &coulomb_landings);
      PlanAnswer a = unreachableAnswer(m, current, goal, rowFrom(m, current, std::numeric_limits<double>::infinity()),
                                       std::numeric_limits<double>::quiet_NaN(), closest,
                                       unreachableMessage(m, current, goal), bounded, coulomb_landings);
      a.coulomb_bounded = a.success && m.coulomb != nullptr;
      return a;
    }
    return failure("Q-learning's greedy policy does not reach the target from " + formatNumber(current) + " rad after " +
                   formatNumber(policy.episodes) + " episodes (dp reaches it in " + formatNumber(exact.steps[start]) +
                   " steps; raise q_learning/max_episodes or use method dp)");
  }
  const PivotCommand action = m.mdp.actions()[policy.first_action];
  const Transition t = m.mdp.evaluate(current, action);
  const double p = successProbability(m.mdp, current, action, goal, steps, policy.steps, noise_);
  PlanAnswer answer = answerFor(m, current, t, action, steps, p);
  answer.message = (steps == 1 ? std::string("reaches the target in one step")
                               : "first of " + formatNumber(steps) + " steps") +
                   " (Q-learning, " + formatNumber(policy.episodes) + " episodes, greedy from the grid state " +
                   formatNumber(m.mdp.states().value(start)) + " rad)";
  return answer;
}

PlanAnswer PivotPlanner::unreachableAnswer(const ModelCache& m, double current, const GoalRegion& goal,
                                           const std::vector<Transition>& row, double only_distance, bool closest,
                                           const std::string& why, const std::vector<bool>& bounded,
                                           const std::vector<double>& coulomb_landings) const {
  if (!closest) return failure(why);
  // The landing nearest the target, among the actions that keep the tool (the planner's contact
  // limit) when one does; it must bring the tool closer than it is, by more than the landing
  // error a model can be trusted with anyway (a tenth of the tolerance), or it teaches nothing.
  const double required = std::abs(current - goal.target) - 0.1 * goal.tolerance;
  std::size_t chosen = row.size();
  double chosen_gap = std::numeric_limits<double>::infinity();
  bool chosen_safe = false;
  for (std::size_t a = 0; a < row.size(); ++a) {
    const PivotCommand& action = m.mdp.actions()[a];
    if (!std::isnan(only_distance) && action.finger_distance != only_distance) continue;
    if (!bounded.empty() && !bounded[a]) continue;
    if (row[a].failed() || !row[a].stopped() || action.velocity == 0.0) continue;
    const double gap = std::abs(row[a].final_angle - goal.target);
    // Under the Coulomb bound a step that the guess says barely moves the tool may still teach
    // (the Coulomb-only belief takes it closer): the guess is what is in doubt.
    const bool teaches =
        gap < required || (!coulomb_landings.empty() && std::abs(coulomb_landings[a] - goal.target) < required);
    if (!teaches) continue;
    const bool safe = m.keeps[a];
    if (chosen_safe && !safe) continue;
    if ((safe && !chosen_safe) || gap < chosen_gap - 1e-9) {
      chosen = a;
      chosen_gap = gap;
      chosen_safe = safe;
    }
  }
  if (chosen == row.size()) return failure(why + "; no action brings the tool closer to it");
  PlanAnswer answer = answerFor(m, current, row[chosen], m.mdp.actions()[chosen], kUnreachable, 0.0);
  answer.message = why + " under this friction estimate (mu " + formatNumber(friction_.mu) + ", xi " +
                   formatNumber(friction_.xi) + "): the closest landing instead, " +
                   formatNumber(answer.predicted_angle - goal.target) + " rad from the target";
  return answer;
}

bool PivotPlanner::keepsTheTool(double finger_distance) const {
  return noise_.contactLoss(tool_.d0 - finger_distance) <= config_.noise.max_contact_loss;
}

double farthestFingerDistance(const std::vector<double>& distances, const std::vector<double>& tried) {
  double chosen = std::numeric_limits<double>::quiet_NaN(), chosen_gap = -1.0;
  for (double d : distances) {
    double gap = std::numeric_limits<double>::infinity();
    for (double t : tried) gap = std::min(gap, std::abs(d - t));
    if (gap > chosen_gap + 1e-12) {  // grid values are not exact: 0.0187 - 0.0179 != 0.0179 - 0.0171
      chosen = d;
      chosen_gap = gap;
    }
  }
  return chosen;
}

PlanAnswer PivotPlanner::answerFor(const ModelCache& m, double current, const Transition& t, const PivotCommand& a,
                                   int steps, double probability) const {
  PlanAnswer answer;
  answer.success = true;
  answer.initial_velocity = a.velocity;
  answer.finger_distance = a.finger_distance;
  answer.predicted_angle = t.final_angle;
  answer.predicted_stop_time = t.stop_time;
  answer.held_at_stop = t.heldAtStop();
  // The table's transitions use a coarse step with gravity; the reported prediction (and the
  // stop time the executor closes the fingers at) uses the core's default step.
  if (!m.mdp.model().gravity.isZero() && a.velocity != 0.0) {
    IntegrationOptions fine;
    fine.max_time = config_.mdp.integration.max_time;
    const RotationResult<double> r = simulateRelease(m.mdp.model(), current, a.velocity, a.finger_distance,
                                                     m.mdp.config().stopAt(current, a.velocity), fine);
    answer.predicted_angle = r.final_angle;
    answer.predicted_stop_time = r.stop_time;
    answer.held_at_stop = r.outcome == PivotOutcome::kHeld;
  }
  answer.steps_to_goal = steps;
  answer.success_probability = probability;
  answer.contact_loss_probability = noise_.contactLoss(tool_.d0 - a.finger_distance);
  answer.mu = friction_.mu;
  answer.xi = friction_.xi;
  return answer;
}

namespace {
/// What the arm's velocity envelope leaves of the grid at `current` (empty without an envelope).
std::string envelopeNote(const VelocityEnvelope& envelope, double current) {
  if (envelope.empty()) return "";
  return " within the arm's velocity envelope (from " + formatNumber(current) + " rad at most " +
         formatNumber(envelope.limit(current, 1.0)) + " rad/s towards larger and " + formatNumber(envelope.limit(current, -1.0)) +
         " rad/s towards smaller angles)";
}
}  // namespace

std::string PivotPlanner::unreachableMessage(const ModelCache& m, double current, const GoalRegion& goal) const {
  const UniformGrid& v = m.mdp.actions().velocities();
  std::string why = "target " + formatNumber(goal.target) + " rad (tolerance " + formatNumber(goal.tolerance) +
                    ") is unreachable from " + formatNumber(current) + " rad with velocities " + formatNumber(v.min()) + ".." +
                    formatNumber(v.max()) + " rad/s and the configured finger distances";
  if (goal.target < current && v.min() >= 0.0) why += " (the actions turn the tool only towards larger angles)";
  why += envelopeNote(m.mdp.config().envelope, current);
  return why;
}

}  // namespace baxter_pivoting
