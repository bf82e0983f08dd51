// Unit tests for the goal checks and the clipped echo (pivot_goal.h).
#include <gtest/gtest.h>

#include <string>

#include "baxter_pivoting/execution/pivot_goal.h"
#include "baxter_pivoting/planner/pivot_mdp.h"

using namespace baxter_pivoting;

TEST(Goal, DefaultsAreFilledIn) {
  PivotGoalLimits limits;
  PivotGoalRequest goal;
  goal.target_angle = 0.79;
  const auto r = resolveGoal(goal, limits, 0.05, 8);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.tolerance, 0.05);
  EXPECT_EQ(r.max_attempts, 8u);
  EXPECT_EQ(r.side, "left");
  goal.tolerance = 0.1;
  goal.max_attempts = 3;
  goal.side = "left";
  const auto s = resolveGoal(goal, limits, 0.05, 8);
  ASSERT_TRUE(s.valid);
  EXPECT_DOUBLE_EQ(s.tolerance, 0.1);
  EXPECT_EQ(s.max_attempts, 3u);
}

TEST(Goal, BadGoalsAreRejectedWithAReason) {
  PivotGoalLimits limits;
  auto reason = [&](PivotGoalRequest g) {
    const auto r = resolveGoal(g, limits, 0.05, 8);
    EXPECT_FALSE(r.valid);
    return r.reason;
  };
  PivotGoalRequest g;
  g.target_angle = NAN;
  EXPECT_NE(reason(g).find("target_angle"), std::string::npos);
  g.target_angle = 4.0;
  EXPECT_NE(reason(g).find("outside"), std::string::npos);
  g.target_angle = 0.5;
  g.tolerance = -0.1;
  EXPECT_NE(reason(g).find("tolerance"), std::string::npos);
  g.tolerance = INFINITY;
  EXPECT_NE(reason(g).find("tolerance"), std::string::npos);
  g.tolerance = 0.0;
  g.max_attempts = 1000;
  EXPECT_NE(reason(g).find("max_attempts"), std::string::npos);
  g.max_attempts = 0;
  g.side = "middle";
  EXPECT_NE(reason(g).find("side"), std::string::npos);
  g.side = "right";
  EXPECT_NE(reason(g).find("right"), std::string::npos);
}

TEST(Goal, AHugeSideIsQuotedCut) {
  PivotGoalRequest g;
  g.target_angle = 0.5;
  g.side = std::string(10000, 'x');
  const auto r = resolveGoal(g, PivotGoalLimits{}, 0.05, 8);
  EXPECT_FALSE(r.valid);
  EXPECT_LT(r.reason.size(), 200u) << r.reason.substr(0, 300);
  EXPECT_NE(r.reason.find("10000 characters"), std::string::npos) << r.reason;
}

TEST(ClipEchoed, KeepsShortTextAndCutsLongText) {
  EXPECT_EQ(clipEchoed("left"), "left");
  EXPECT_EQ(clipEchoed(std::string(40, 'a')), std::string(40, 'a'));
  EXPECT_EQ(clipEchoed(std::string(41, 'a')), std::string(40, 'a') + "... (41 characters)");
  EXPECT_EQ(clipEchoed("abcdef", 3), "abc... (6 characters)");
}

TEST(Goal, ToleranceTest) {  // the executor's test of a goal is the planner's GoalRegion
  EXPECT_TRUE((GoalRegion{0.79, 0.05}.contains(0.80)));
  EXPECT_TRUE((GoalRegion{0.79, 0.05}.contains(0.745)));
  EXPECT_FALSE((GoalRegion{0.79, 0.05}.contains(0.70)));
  EXPECT_FALSE((GoalRegion{0.79, 0.05}.contains(NAN)));
}
