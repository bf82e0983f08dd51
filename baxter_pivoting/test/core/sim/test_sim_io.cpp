// The simulated IO and navigators: inputs and outputs as on the robot, a test's press, the lights
// in the navigator's state (sim/sim_io.h).
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "baxter_pivoting/sim/sim_io.h"

using namespace baxter_pivoting;

TEST(SimIo, HasTheComponentsSdkProgramsOpen) {
  SimIo io;
  for (const char* input : {"left_lower_cuff", "right_upper_button", "left_lower_button", "right_shoulder_button",
                            "left_itb_button0", "torso_right_itb_button2"}) {
    ASSERT_TRUE(io.digital().count(input)) << input;
    EXPECT_TRUE(io.digital().at(input).input_only) << input;
    EXPECT_FALSE(io.digital().at(input).state) << input;
  }
  for (const char* light : {"left_inner_light", "left_outer_light", "torso_left_inner_light", "right_outer_light"}) {
    ASSERT_TRUE(io.digital().count(light)) << light;
    EXPECT_FALSE(io.digital().at(light).input_only) << light;
  }
  ASSERT_TRUE(io.analog().count("torso_fan"));
  EXPECT_FALSE(io.analog().at("torso_fan").input_only);
  ASSERT_TRUE(io.analog().count("left_hand_range"));
  EXPECT_TRUE(io.analog().at("left_hand_range").input_only);
  EXPECT_EQ(SimIo::navigatorNames().size(), 4u);
}

TEST(SimIo, OutputsFollowTheirCommandAndShowInTheNavigator) {
  SimIo io;
  EXPECT_EQ(io.setDigitalOutput("left_outer_light", true), "");
  EXPECT_TRUE(io.digital().at("left_outer_light").state);
  const SimNavigatorState nav = io.navigator("left");
  EXPECT_FALSE(nav.lights[0]);
  EXPECT_TRUE(nav.lights[1]);
  EXPECT_FALSE(io.navigator("right").lights[1]);
  EXPECT_EQ(io.setDigitalOutput("left_outer_light", false), "");
  EXPECT_FALSE(io.navigator("left").lights[1]);
  EXPECT_EQ(io.setAnalogOutput("torso_fan", 42.0), "");
  EXPECT_DOUBLE_EQ(io.analog().at("torso_fan").value, 42.0);
}

TEST(SimIo, InputsRefuseCommandsAndOutputsRefuseInjection) {
  SimIo io;
  EXPECT_NE(io.setDigitalOutput("left_lower_cuff", true), "");
  EXPECT_FALSE(io.digital().at("left_lower_cuff").state);
  EXPECT_NE(io.setDigitalOutput("no_such_light", true), "");
  EXPECT_NE(io.setAnalogOutput("left_hand_range", 3.0), "");
  EXPECT_NE(io.setAnalogOutput("torso_fan", 101.0), "");
  EXPECT_NE(io.setAnalogOutput("torso_fan", std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_DOUBLE_EQ(io.analog().at("torso_fan").value, 0.0);
  EXPECT_NE(io.inject("left_inner_light", 1.0), "");
  EXPECT_NE(io.inject("torso_fan", 10.0), "");
  EXPECT_FALSE(io.digital().at("left_inner_light").state);
}

TEST(SimIo, APressShowsInTheInputAndTheNavigator) {
  SimIo io;
  EXPECT_EQ(io.inject("left_lower_cuff", 1.0), "");
  EXPECT_TRUE(io.digital().at("left_lower_cuff").state);
  EXPECT_EQ(io.inject("torso_left_itb_button1", 1.0), "");
  EXPECT_TRUE(io.navigator("torso_left").buttons[1]);
  EXPECT_FALSE(io.navigator("torso_left").buttons[0]);
  EXPECT_EQ(io.inject("torso_left_itb_button1", 0.0), "");
  EXPECT_FALSE(io.navigator("torso_left").buttons[1]);
  EXPECT_EQ(io.inject("right_itb_wheel", 200.0), "");
  EXPECT_EQ(io.navigator("right").wheel, 200u);
  EXPECT_EQ(io.inject("left_hand_range", 120.0), "");
  EXPECT_DOUBLE_EQ(io.analog().at("left_hand_range").value, 120.0);
}

TEST(SimIo, BadPressesChangeNothing) {
  SimIo io;
  EXPECT_NE(io.inject("left_lower_cuff", 0.5), "");
  EXPECT_NE(io.inject("left_lower_cuff", std::numeric_limits<double>::infinity()), "");
  EXPECT_FALSE(io.digital().at("left_lower_cuff").state);
  EXPECT_NE(io.inject("right_itb_wheel", 256.0), "");
  EXPECT_NE(io.inject("right_itb_wheel", 1.5), "");
  EXPECT_NE(io.inject("middle_itb_wheel", 1.0), "");
  EXPECT_EQ(io.navigator("right").wheel, 0u);
  EXPECT_NE(io.inject("nothing", 1.0), "");
  EXPECT_THROW(io.navigator("middle"), std::out_of_range);
}
