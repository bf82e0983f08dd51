// The discretised problem: grid sizes of both paper set-ups, transitions equal to simulate(),
// snapping and failures, the exactness of the velocity pruning, and the accuracy of the coarse
// integration used with gravity.
#include <gtest/gtest.h>

#include <limits>

#include <cstdio>

#include "baxter_pivoting/planner/pivot_mdp.h"
#include "planner_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::testing;

TEST(PlannerMdp, PaperGridsHave36StatesAnd380Actions) {
  for (double v_max : {15.0, 21.0}) {
    const PivotMdp mdp(paperConfig(v_max).mdp, paperModel());
    EXPECT_EQ(mdp.states().size(), 36u);
    EXPECT_EQ(mdp.actions().size(), 380u) << "v_max " << v_max;
    EXPECT_NEAR(mdp.actions()[379].velocity, v_max, 1e-9);
    EXPECT_DOUBLE_EQ(mdp.actions()[379].finger_distance, 0.0187);
    EXPECT_DOUBLE_EQ(mdp.actions()[1].finger_distance, 0.0175);  // distance varies fastest
    EXPECT_DOUBLE_EQ(mdp.actions()[5].velocity, mdp.actions().velocities().step());
  }
}

TEST(PlannerMdp, GridNearestSnapsAndRejectsOutside) {
  const UniformGrid g({0.0, 1.75, 0.05}, "states");
  EXPECT_EQ(g.nearest(0.0), 0);
  EXPECT_EQ(g.nearest(0.52), 10);
  EXPECT_EQ(g.nearest(1.77), 35);
  EXPECT_EQ(g.nearest(-0.02), 0);
  EXPECT_EQ(g.nearest(1.78), -1);
  EXPECT_EQ(g.nearest(-0.03), -1);
  EXPECT_EQ(g.nearest(std::nan("")), -1);
}

TEST(PlannerMdp, TransitionIsTheDynamicsCorePredictionSnapped) {
  const PivotMdp mdp(paperConfig().mdp, paperModel());
  const TransitionTable table(mdp);
  for (std::size_t s : {0u, 7u, 20u})
    for (std::size_t a : {5u, 101u, 250u}) {
      const PivotCommand act = mdp.actions()[a];
      const auto r = simulate(mdp.model(), mdp.states().value(s), act.velocity, act.finger_distance);
      const Transition& t = table.at(s, a);
      if (r.final_angle > 1.775) {
        EXPECT_TRUE(t.failed());
        continue;
      }
      EXPECT_DOUBLE_EQ(t.final_angle, r.final_angle);
      EXPECT_NEAR(t.stop_time, r.stop_time, 1e-6);
      EXPECT_EQ(t.next_state, mdp.states().nearest(r.final_angle));
    }
}

TEST(PlannerMdp, LeavingTheRangeIsAFailure) {
  const PivotMdp mdp(paperConfig().mdp, paperModel());
  // From the top state, any real push overshoots 1.775 rad.
  const Transition t = mdp.evaluate(1.75, {15.0, 0.0187});
  EXPECT_TRUE(t.failed());
  EXPECT_EQ(mdp.evaluate(1.75, {0.0, 0.0171}).next_state, 35);  // no push: stays
}

// Pruning claims every faster action of a finger distance fails once one overshoots; check it
// against evaluating every action, with and without gravity (gravity pulling both ways).
TEST(PlannerMdp, VelocityPruningMatchesEvaluatingEverything) {
  MdpConfig both_ways = paperConfig().mdp;
  both_ways.velocities = {-15.0, 15.0, 0.5};  // negative velocities are walked down from zero
  for (const MdpConfig& config : {paperConfig().mdp, both_ways})
  for (double g : {0.0, -9.81, 9.81, 4.0}) {
    const PivotMdp mdp(config, paperModel(g));
    const TransitionTable table(mdp);
    std::size_t pruned = 0;
    for (std::size_t s = 0; s < table.states(); s += 5)
      for (std::size_t a = 0; a < table.actions(); ++a) {
        const Transition full = mdp.evaluate(mdp.states().value(s), mdp.actions()[a]);
        const Transition& t = table.at(s, a);
        ASSERT_EQ(t.failed(), full.failed()) << "g " << g << " s " << s << " a " << a << " v_min " << config.velocities.min;
        if (!t.failed()) {
          EXPECT_DOUBLE_EQ(t.final_angle, full.final_angle);
        }
      }
    pruned = table.states() * table.actions() - table.simulations();
    if (g == 0.0) {
      EXPECT_GT(pruned, 0u);  // the pruning does something
    }
    EXPECT_EQ(table.forwardOnly(), config.velocities.min >= 0.0);
  }
}

// The planner fills the table only up to the grid state above a goal; its DP must equal the one on
// the full table for every goal, in any order of goals (the table grows between them).
TEST(PlannerMdp, TableFilledForAGoalGivesTheFullTablesDp) {
  for (double g : {0.0, -9.81, 9.81}) {
    const PivotMdp mdp(paperConfig().mdp, paperModel(g));
    const TransitionTable full(mdp);
    TransitionTable lazy(mdp, true);
    ASSERT_TRUE(lazy.forwardOnly());
    EXPECT_EQ(lazy.simulations(), 0u);
    for (double target : {0.52, 0.2, 1.3, 0.79, 0.03, 1.75, 0.97}) {
      for (double tolerance : {0.1, 0.03}) {
        const GoalRegion goal{target, tolerance};
        lazy.ensureForGoal(target + tolerance);
        const StepsToGoal a = solveShortestPath(lazy, goal), b = solveShortestPath(full, goal);
        EXPECT_EQ(a.steps, b.steps) << "g " << g << " target " << target << " tolerance " << tolerance;
        // What the lazy table did compute is what the full one holds.
        for (std::size_t s = 0; s < lazy.states(); s += 4)
          for (std::size_t act = 0; act < lazy.actions(); act += 3)
            if (!lazy.at(s, act).failed()) {
              ASSERT_EQ(lazy.at(s, act).final_angle, full.at(s, act).final_angle);
            }
      }
    }
    EXPECT_LE(lazy.simulations(), full.simulations());
  }
  // A low goal needs a small part of the table.
  const PivotMdp mdp(paperConfig().mdp, paperModel(-9.81));
  TransitionTable lazy(mdp, true);
  const double limit = lazy.limitFor(0.62);
  for (std::size_t s = 0; mdp.states().value(s) <= 0.62; ++s) lazy.ensure(s, limit);
  EXPECT_LT(lazy.simulations(), TransitionTable(mdp).simulations() / 3);
}

// Filled on one thread or on several, in any order of goals, every entry is the same: each
// (state, finger distance) pair owns its frontier and its entries.
TEST(PlannerMdp, TableEntriesDoNotDependOnTheThreadCount) {
  MdpConfig config = paperConfig().mdp;
  config.velocities = {-15.0, 15.0, 0.2};  // negative velocities too: filled whole
  for (double g : {0.0, -1.7}) {
    const PivotMdp mdp(config, paperModel(g));
    TransitionTable one(mdp, true), three(mdp, true);
    for (double limit : {0.4, 0.9, std::numeric_limits<double>::infinity()}) {
      one.ensureRows(0, one.states(), limit, 1);
      three.ensureRows(2, three.states(), limit, 3);
      three.ensureRows(0, 2, limit, 3);
    }
    EXPECT_EQ(one.simulations(), three.simulations());
    for (std::size_t s = 0; s < one.states(); ++s)
      for (std::size_t a = 0; a < one.actions(); ++a) {
        const Transition &x = one.at(s, a), &y = three.at(s, a);
        ASSERT_EQ(x.next_state, y.next_state) << "g " << g << " s " << s << " a " << a;
        if (std::isfinite(x.final_angle) || std::isfinite(y.final_angle)) {
          ASSERT_EQ(x.final_angle, y.final_angle);
        }
      }
  }
}

TEST(PlannerMdp, LimitForAGoalIsHalfAStepAboveItsTopGridState) {
  const PivotMdp mdp(paperConfig().mdp, paperModel());
  const TransitionTable t(mdp, true);
  EXPECT_NEAR(t.limitFor(0.62), 0.625, 1e-12);
  EXPECT_NEAR(t.limitFor(0.60), 0.625, 1e-12);
  EXPECT_NEAR(t.limitFor(0.599), 0.575, 1e-12);
  EXPECT_NEAR(t.limitFor(5.0), 1.775, 1e-12);
}

// The table uses a coarser RK4 than the core's default when gravity is on; measure the error.
TEST(PlannerMdp, CoarseIntegrationAgreesWithDefaultWithGravity) {
  for (double g : {-9.81, -1.7, 9.81}) {
    const PivotMdp mdp(paperConfig().mdp, paperModel(g));
    const TransitionTable table(mdp);
    double worst = 0.0;
    int disagree = 0, compared = 0;
    for (std::size_t s = 0; s < table.states(); s += 3)
      for (std::size_t a = 0; a < table.actions(); a += 3) {
        const Transition& t = table.at(s, a);
        const PivotCommand act = mdp.actions()[a];
        const auto exact = simulate(mdp.model(), mdp.states().value(s), act.velocity, act.finger_distance);
        const bool exact_ok = (exact.outcome == PivotOutcome::kHeld || exact.outcome == PivotOutcome::kSlipsBack) &&
                              mdp.states().nearest(exact.final_angle) >= 0;
        // Outcomes may differ only where the tiny integration error straddles a snapping
        // boundary (half-way between grid values, or the range ends).
        const double step = mdp.states().step();
        const double x = (exact.final_angle - mdp.states().min()) / step;
        const double to_boundary = std::abs(x - std::floor(x) - 0.5) * step;
        if (!exact_ok || t.failed()) {
          if (exact_ok != !t.failed()) {
            ++disagree;
            EXPECT_LT(to_boundary, 1e-3) << "s " << s << " a " << a;
          }
          continue;
        }
        worst = std::max(worst, std::abs(exact.final_angle - t.final_angle));
        if (t.next_state != mdp.states().nearest(exact.final_angle)) {
          ++disagree;
          EXPECT_LT(to_boundary, 1e-3) << "s " << s << " a " << a;
        }
        ++compared;
      }
    std::printf("g_p %.2f: coarse vs default RK4 over %d transitions: worst %.2e rad, %d snap/failure differences\n",
                g, compared, worst, disagree);
    EXPECT_GT(compared, 500);
    EXPECT_LT(worst, 1e-3);
    EXPECT_LT(disagree, compared / 100);
  }
}

TEST(PlannerMdp, BadConfigurationNamesTheSetting) {
  MdpConfig c;
  c.finger_distances = {0.0171, 0.0190};
  try {
    PivotMdp mdp(c, paperModel());
    FAIL() << "accepted a finger distance past d0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("finger_distances"), std::string::npos) << e.what();
  }
  c = MdpConfig{};
  c.states.step = 0.0;
  EXPECT_THROW(PivotMdp(c, paperModel()), std::invalid_argument);
  c = MdpConfig{};
  c.tolerance = -0.1;
  EXPECT_THROW(PivotMdp(c, paperModel()), std::invalid_argument);
}
