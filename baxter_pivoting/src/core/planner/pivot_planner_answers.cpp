// The planner's answers (pivot_planner.h): DP's and Q-learning's choice of the first step, the
// closest landing when nothing reaches the target, and the answer's fields and messages.
#include "baxter_pivoting/planner/pivot_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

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
/// What restricted the first step, for a message that no plan reaches the goal ("" for nothing).
std::string firstStepLimits(double only_distance, bool bound) {
  std::string why;
  if (!std::isnan(only_distance)) why += " when the first step must use the finger distance " + formatNumber(only_distance) + " m";
  if (bound) why += " by a first step that stays inside the state grid with no viscous friction";
  return why;
}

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

const StepsToGoal& PivotPlanner::shortestPaths(ModelCache& m, const GoalRegion& goal) {
  const auto key = std::make_pair(goal.target, goal.tolerance);
  auto it = m.dp.find(key);
  if (it == m.dp.end()) {
    m.table.ensureForGoal(goal.target + goal.tolerance);
    it = m.dp.emplace(key, solveShortestPath(m.table, goal)).first;
    ++stats_.dp_solves;
  }
  return it->second;
}

PlanAnswer PivotPlanner::planDp(ModelCache& m, double current, const GoalRegion& goal, double only_distance,
                                bool closest, int max_steps) {
  // Turning forwards only, nothing beyond the grid state just above the goal can lead into it:
  // compute the table only that far (the rows of the states up to the goal).
  const double upper = goal.target + goal.tolerance;
  const double limit = m.table.forwardOnly() ? m.table.limitFor(upper) : std::numeric_limits<double>::infinity();
  const auto policy_key = std::make_pair(goal.target, goal.tolerance);
  const StepsToGoal& steps = shortestPaths(m, goal);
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
    const std::string why = unreachableMessage(m, current, goal) + firstStepLimits(only_distance, bound);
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
    return failedPlan("Q-learning's greedy policy does not reach the target from " + formatNumber(current) + " rad after " +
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
  if (!closest) return failedPlan(why);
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
  if (chosen == row.size()) return failedPlan(why + "; no action brings the tool closer to it");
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
