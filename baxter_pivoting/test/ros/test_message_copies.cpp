// The core's field-by-name copies (util/copy_fields.h) against the real generated messages: the
// planner node's PlanPivot request -> PlanRequest and PlanAnswer -> response, and the executor's
// AttemptEntry -> AttemptRecord. A field renamed in a .msg/.srv stops this from compiling; a field
// dropped from a list leaves its default here and fails.
#include <gtest/gtest.h>

#include "baxter_pivoting/AttemptRecord.h"
#include "baxter_pivoting/PlanPivot.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {
namespace {

TEST(MessageCopies, PlanPivotRequestBecomesAPlanRequest) {
  PlanPivot::Request req;
  req.current_angle = 0.11;
  req.target_angle = 0.79;
  req.tolerance = 0.05;
  req.gravity = -1.7;
  req.gravity_direction = 0.3;
  req.method = "q_learning";
  req.explore_away_from = {0.0171, 0.0183};
  req.closest_if_unreachable = true;
  const PlanRequest r = toPlanRequest(req);
  EXPECT_EQ(r.current_angle, 0.11);
  EXPECT_EQ(r.target_angle, 0.79);
  EXPECT_EQ(r.tolerance, 0.05);
  EXPECT_EQ(r.gravity, -1.7);
  EXPECT_EQ(r.gravity_direction, 0.3);
  EXPECT_EQ(r.method, "q_learning");
  EXPECT_EQ(r.explore_away_from, (std::vector<double>{0.0171, 0.0183}));
  EXPECT_TRUE(r.closest_if_unreachable);
}

TEST(MessageCopies, PlanAnswerFillsTheResponsesActionFields) {
  PlanAnswer a;
  a.success = true;
  a.message = "ok";
  a.initial_velocity = 20.4;
  a.finger_distance = 0.0187;
  a.predicted_stop_time = 0.31;
  a.steps_to_goal = 1;
  a.success_probability = 0.83;
  a.contact_loss_probability = 0.02;
  a.coulomb_bounded = true;
  PlanPivot::Response res;
  copyPlannedAction(a, res);
  EXPECT_TRUE(res.success);
  EXPECT_EQ(res.message, "ok");
  EXPECT_EQ(res.initial_velocity, 20.4);
  EXPECT_EQ(res.finger_distance, 0.0187);
  EXPECT_EQ(res.predicted_stop_time, 0.31);
  EXPECT_EQ(res.steps_to_goal, 1);
  EXPECT_EQ(res.success_probability, 0.83);
  EXPECT_EQ(res.contact_loss_probability, 0.02);
  EXPECT_TRUE(res.coulomb_bounded);
}

TEST(MessageCopies, AttemptEntryBecomesAnAttemptRecord) {
  AttemptEntry e;
  e.attempt = 3;
  e.start_angle = 0.11;
  e.initial_velocity = 12.5;
  e.finger_distance = 0.0187;
  e.gravity = -1.7;
  e.predicted_angle = 0.8;
  e.observed_angle = 0.77;
  e.mu = 0.003;
  e.xi = 0.9;
  e.reached = true;
  const AttemptRecord r = toAttemptRecord<AttemptRecord>(e);
  EXPECT_EQ(r.attempt, 3u);
  EXPECT_EQ(r.start_angle, 0.11);
  EXPECT_EQ(r.initial_velocity, 12.5);
  EXPECT_EQ(r.finger_distance, 0.0187);
  EXPECT_EQ(r.gravity, -1.7);
  EXPECT_EQ(r.predicted_angle, 0.8);
  EXPECT_EQ(r.observed_angle, 0.77);
  EXPECT_EQ(r.mu, 0.003);
  EXPECT_EQ(r.xi, 0.9);
  EXPECT_TRUE(r.reached);
}

}  // namespace
}  // namespace baxter_pivoting
