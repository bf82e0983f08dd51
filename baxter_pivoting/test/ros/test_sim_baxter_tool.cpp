// sim_baxter's tool through Baxter's interface, the three stages by hand: grip, swing the arm about
// s0 (the pivot axis is vertical at the start pose), open the fingers to d while moving, stop.
//   ~stop: abrupt -> the tool ends where the dynamics core predicts for Eq. 7's initial velocity
//          gentle -> it takes noticeably less (the synchronisation error the paper folds into mu)
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

class SimToolTest : public SimBaxterFixture {
 protected:
  double param(const std::string& name) {
    double v = NAN;
    EXPECT_TRUE(nh_.getParam(name, v)) << name;
    return v;
  }
  // Publishes v at 200 Hz for `duration` s, or until stop() holds.
  void drive(const Eigen::VectorXd& v, double duration, const std::function<bool()>& stop = nullptr) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(duration);
    while (ros::WallTime::now() < end && !(stop && stop())) {
      sendVelocities(v);
      sleep(0.005);
    }
  }
};

TEST_F(SimToolTest, StopHandsTheToolEq7sVelocity) {
  std::string stop_kind = "abrupt";
  ros::NodeHandle("~").getParam("stop", stop_kind);
  ASSERT_TRUE(stop_kind == "abrupt" || stop_kind == "gentle");

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped gripper_T_pivot_msg;
  try {  // a missing transform is a test failure, not an abort without a result file
    gripper_T_pivot_msg = buffer.lookupTransform(side_ + "_gripper", "pivot", ros::Time(0), ros::Duration(10.0));
  } catch (const tf2::TransformException& e) {
    FAIL() << "no transform " << side_ << "_gripper <- pivot within 10 s: " << e.what();
  }
  const Eigen::Isometry3d gripper_T_pivot = tf2::transformToEigen(gripper_T_pivot_msg.transform);

  ros::ServiceClient set_angle = nh_.serviceClient<SetToolAngle>("/pivot/sim/set_tool_angle");
  ASSERT_TRUE(set_angle.waitForExistence(ros::Duration(5.0)));
  SetToolAngle srv;
  srv.request.angle = NAN;
  ASSERT_TRUE(set_angle.call(srv));
  EXPECT_FALSE(srv.response.success) << "a NaN angle is refused";
  srv.request.angle = 0.0;
  ASSERT_TRUE(set_angle.call(srv));
  ASSERT_TRUE(srv.response.success);

  // Stage 1: gripped (the fingers start closed at 0 %), ramp s0 up to 0.5 rad/s in 1 s.
  ASSERT_EQ(gripper().calibrated, EndEffectorState::STATE_TRUE);
  const double omega_s0 = 0.5;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(7);
  for (int k = 1; k <= 200; ++k) {
    v[0] = omega_s0 * k / 200.0;
    drive(v, 0.005);
  }
  // Stage 2: while moving steadily, open the fingers to d (noise is off: exactly d).
  const double d = 0.0183;
  const double percent = (d - param("/pivot/gripper/closed_distance")) / param("/pivot/gripper/metres_per_percent");
  sendGripper("go", "{\"position\": " + std::to_string(percent) + "}");
  drive(v, 0.3);
  drive(v, 2.0, [&] { return gripper().moving == EndEffectorState::STATE_FALSE; });
  ASSERT_EQ(gripper().moving, EndEffectorState::STATE_FALSE);
  drive(v, 0.1);
  const double theta_before = trueAngle();
  EXPECT_NEAR(theta_before, 0.0, 2e-3) << "gripped, or at steady speed, the tool stays put";

  // The pivot frame's motion just before the stop, from the kinematics.
  const Eigen::VectorXd q_stop = q(), qd_stop = qd();
  EXPECT_NEAR(qd_stop[0], omega_s0, 1e-9);
  const Eigen::Isometry3d base_T_pivot = kinematics_->forward(q_stop) * gripper_T_pivot;
  const Eigen::Matrix<double, 6, 1> twist = kinematics_->jacobianAt(q_stop, gripper_T_pivot) * qd_stop;
  const Eigen::Matrix3d pivot_R_base = base_T_pivot.linear().transpose();
  const Eigen::Vector3d v_p = pivot_R_base * twist.head<3>(), w_p = pivot_R_base * twist.tail<3>();
  const Eigen::Vector3d g_p = pivot_R_base * Eigen::Vector3d(0, 0, -9.81);

  // Stage 3: stop (the deceleration is the configured joint acceleration limit).
  drive(Eigen::VectorXd::Zero(7), 0.05);
  double last = trueAngle();
  ros::WallTime still_since = ros::WallTime::now();
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::WallTime::now() < give_up && ros::WallTime::now() - still_since < ros::WallDuration(0.3)) {
    sendVelocities(Eigen::VectorXd::Zero(7));
    sleep(0.005);
    const double now = trueAngle();
    if (std::abs(now - last) > 1e-6) still_since = ros::WallTime::now();
    last = now;
  }
  const double final_angle = trueAngle();

  PivotModel<double> model;
  model.tool.inertia = param("/pivot/tool/inertia");
  model.tool.mass = param("/pivot/tool/mass");
  model.tool.radius = param("/pivot/tool/radius");
  model.tool.d0 = param("/pivot/tool/d0");
  model.friction = FrictionParameters<double>::make(param("/pivot/sim_baxter/true_friction/mu"),
                                                    param("/pivot/sim_baxter/true_friction/xi"));
  model.gravity = InPlaneGravity::fromPivotFrame(g_p.x(), g_p.y());
  const double omega0 = angularVelocityFromGripper(v_p.x(), v_p.y(), w_p.z(), theta_before, model.tool.radius);
  const RotationResult<double> predicted = simulate(model, theta_before, omega0, d);
  ASSERT_EQ(predicted.outcome, PivotOutcome::kHeld);
  const double turn = predicted.final_angle - theta_before;
  ASSERT_GT(std::abs(turn), 0.05) << "the setup turns the tool by a measurable angle";
  ROS_INFO("stop %s: omega0 %.3f rad/s, predicted turn %.4f rad, simulated %.4f rad", stop_kind.c_str(), omega0, turn,
           final_angle - theta_before);
  if (stop_kind == "abrupt") {
    EXPECT_NEAR(final_angle - theta_before, turn, 0.05 * std::abs(turn));
  } else {
    EXPECT_LT(std::abs(final_angle - theta_before), 0.8 * std::abs(turn));
    EXPECT_GT((final_angle - theta_before) * turn, 0.0) << "same direction, only less";
  }
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_tool"); }
