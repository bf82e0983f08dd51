// sim_baxter's electric gripper on Baxter's interface: an uncalibrated go is ignored, calibrate
// then go moves with `moving` set and stops at the target; wrong ids and bad args change nothing.
#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

class SimGripperTest : public SimBaxterFixture {};

TEST_F(SimGripperTest, UncalibratedGoIsIgnoredThenCalibrateAndGoMoves) {
  ASSERT_EQ(gripper().calibrated, EndEffectorState::STATE_FALSE) << "starts uncalibrated, as the robot";
  ASSERT_EQ(gripper().id, 65538u);
  sendGripper("go", "{\"position\": 60.0}");
  sleep(0.5);
  EXPECT_FLOAT_EQ(gripper().position, 0.0f);
  EXPECT_EQ(gripper().moving, EndEffectorState::STATE_FALSE);
  EXPECT_NE(gripper().command, "go") << "an ignored command is not echoed";

  sendGripper("calibrate", "", 131073);  // wrong id: ignored
  sleep(0.3);
  EXPECT_EQ(gripper().moving, EndEffectorState::STATE_FALSE);

  sendGripper("calibrate", "");
  ASSERT_TRUE(waitFor([&] { return gripper_.calibrated == EndEffectorState::STATE_TRUE && gripper_.ready == 1; }, 5.0));
  EXPECT_EQ(gripper().command, "calibrate");
  EXPECT_EQ(gripper().command_sender, "sim_test");
  EXPECT_EQ(gripper().command_sequence, sequence_);

  sendGripper("go", "{\"position\": 60.0}");
  ASSERT_TRUE(waitFor([&] { return gripper_.moving == EndEffectorState::STATE_TRUE; }, 1.0)) << "moving is reported";
  EXPECT_EQ(gripper().ready, EndEffectorState::STATE_FALSE);
  ASSERT_TRUE(waitFor([&] { return gripper_.position > 1.0f && gripper_.position < 59.0f; }, 2.0))
      << "motion takes time";
  ASSERT_TRUE(waitFor([&] { return gripper_.moving == EndEffectorState::STATE_FALSE; }, 5.0)) << "and then stops";
  EXPECT_FLOAT_EQ(gripper().position, 60.0f);
  EXPECT_EQ(gripper().ready, EndEffectorState::STATE_TRUE);
  EXPECT_EQ(gripper().gripping, EndEffectorState::STATE_FALSE) << "60 % is wider than the tool";
}

TEST_F(SimGripperTest, BadArgumentsAndWrongIdChangeNothing) {
  if (gripper().calibrated != EndEffectorState::STATE_TRUE) {
    sendGripper("calibrate", "");
    ASSERT_TRUE(waitFor([&] { return gripper_.calibrated == EndEffectorState::STATE_TRUE && gripper_.ready == 1; }, 5.0));
  }
  const float before = gripper().position;
  sendGripper("go", "position = 10");
  sendGripper("go", "{\"position\": 140}");
  sendGripper("go", "{\"position\": -5}");
  sendGripper("go", "{\"position\": \"ten\"}");
  sendGripper("go", "{\"position\": 10}", 12345);
  sleep(0.6);
  EXPECT_FLOAT_EQ(gripper().position, before);
  EXPECT_EQ(gripper().moving, EndEffectorState::STATE_FALSE);
  // A good command still works afterwards; closing on the tool reports gripping.
  sendGripper("go", "{\"position\": 0}");
  ASSERT_TRUE(waitFor([&] { return gripper_.moving == EndEffectorState::STATE_FALSE && gripper_.position == 0.0f; }, 5.0));
  EXPECT_EQ(gripper().gripping, EndEffectorState::STATE_TRUE);
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_gripper"); }
