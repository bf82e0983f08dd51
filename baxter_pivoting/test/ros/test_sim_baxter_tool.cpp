// sim_baxter's tool through Baxter's interface, the three stages by hand: grip, swing the arm about
// s0 (the pivot axis is vertical at the start pose), open the fingers to d while moving, stop.
// The prediction is the dynamics core's for the WORLD's tool (config/sim.yaml world/*, not the
// shared /pivot/tool the other nodes believe), the world's finger distance (the command through
// the robot's mapping, plus world/gripper/finger_offset) and the initial velocity the world's
// coupling hands over on an instantaneous stop (core SimTool's c: J/r for eq7, m r for rigid_body).
//   ~stop: abrupt -> the tool ends where the dynamics core predicts
//          gentle -> it takes noticeably less (the synchronisation error the paper folds into mu)
//   ~world_differs: true when the launch gave the world another tool or finger offset than the
//          beliefs: the belief's prediction must then be clearly off (the test could not tell
//          otherwise), and the true finger distance must be the command + the offset.
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/sim/sim_tool.h"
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
  ToolParameters tool(const std::string& ns) {
    ToolParameters t;
    t.inertia = param(ns + "/inertia");
    t.mass = param(ns + "/mass");
    t.radius = param(ns + "/radius");
    t.d0 = param(ns + "/d0");
    return t;
  }
  double trueFingerDistance() {
    std::lock_guard<std::mutex> lock(mutex_);
    return finger_distance_;
  }
  void SetUp() override {
    finger_sub_ = nh_.subscribe("/pivot/sim/true_finger_distance", 10, &SimToolTest::onFingers, this);
    SimBaxterFixture::SetUp();
  }
  // Publishes v at 200 Hz for `duration` s, or until stop() holds.
  void drive(const Eigen::VectorXd& v, double duration, const std::function<bool()>& stop = nullptr) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(duration);
    while (ros::WallTime::now() < end && !(stop && stop())) {
      sendVelocities(v);
      sleep(0.005);
    }
  }

 private:
  void onFingers(const std_msgs::Float64& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    finger_distance_ = m.data;
  }
  double finger_distance_ = NAN;
  ros::Subscriber finger_sub_;  // last, so unsubscribed before the data it writes goes
};

TEST_F(SimToolTest, StopHandsTheToolTheWorldsVelocity) {
  std::string stop_kind = "abrupt";
  ros::NodeHandle("~").getParam("stop", stop_kind);
  ASSERT_TRUE(stop_kind == "abrupt" || stop_kind == "gentle");
  bool world_differs = false;
  ros::NodeHandle("~").getParam("world_differs", world_differs);
  const std::string world = "/pivot/sim_baxter/world";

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
  // Stage 2: while moving steadily, open the fingers to d as the executor commands it (the robot's
  // mapping, /pivot/gripper); the world's fingers are at its closed distance + the same percent +
  // its offset (noise is off: no per-go error).
  const double d = 0.0183;
  const double metres_per_percent = param("/pivot/gripper/metres_per_percent");
  const double percent = (d - param("/pivot/gripper/closed_distance")) / metres_per_percent;
  const double finger_offset = param(world + "/gripper/finger_offset");
  const double d_true = param(world + "/gripper/closed_distance") + percent * metres_per_percent + finger_offset;
  sendGripper("go", "{\"position\": " + std::to_string(percent) + "}");
  drive(v, 0.3);
  drive(v, 2.0, [&] { return gripper().moving == EndEffectorState::STATE_FALSE; });
  ASSERT_EQ(gripper().moving, EndEffectorState::STATE_FALSE);
  drive(v, 0.1);
  EXPECT_NEAR(trueFingerDistance(), d_true, 1e-9) << "the true finger distance is the command + the offset";
  if (world_differs) {
    EXPECT_GE(std::abs(finger_offset), 5e-5) << "this launch should give the world a finger offset";
    EXPECT_NEAR(trueFingerDistance() - d, finger_offset, 1e-9);
  }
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

  // The world's tool and friction, and the velocity its coupling hands over on an instant stop:
  // omega = (c / J) v.r_perp + omega_gripper, i.e. Eq. 7 with r replaced by J / c.
  PivotModel<double> model;
  model.tool = tool(world + "/tool");
  model.friction = FrictionParameters<double>::withStaticOrXi(
      param(world + "/friction/mu"), param(world + "/friction/xi"), param(world + "/friction/static"));
  model.gravity = InPlaneGravity::fromPivotFrame(g_p.x(), g_p.y());
  std::string coupling_name;
  ASSERT_TRUE(nh_.getParam(world + "/coupling", coupling_name));
  const InertialCoupling coupling = coupling_name == "eq7" ? InertialCoupling::kEq7 : InertialCoupling::kRigidBody;
  const SimTool core_tool(model.tool, model.friction, coupling, 0.0);
  const double effective_radius = model.tool.pivotInertia() / core_tool.coupling();
  const double omega0 = angularVelocityFromGripper(v_p.x(), v_p.y(), w_p.z(), theta_before, effective_radius);
  const RotationResult<double> predicted = simulate(model, theta_before, omega0, d_true);
  ASSERT_EQ(predicted.outcome, PivotOutcome::kHeld);
  const double turn = predicted.final_angle - theta_before;
  ASSERT_GT(std::abs(turn), 0.05) << "the setup turns the tool by a measurable angle";
  ROS_INFO("stop %s, %s coupling, r %.4f m, d %.5f m: omega0 %.3f rad/s, predicted turn %.4f rad, simulated %.4f rad",
           stop_kind.c_str(), coupling_name.c_str(), model.tool.radius, d_true, omega0, turn, final_angle - theta_before);
  if (world_differs) {
    // What the same stop would do to the beliefs' tool (/pivot/tool, r = 0.084) at the true d, to
    // the world's tool at the commanded d (no offset), and to the beliefs' tool at the commanded d:
    // the simulated tool must be far closer to the world's prediction than to any of these (each
    // alone is 7-16 % of the turn away; the sim matches the world's within ~1 %).
    PivotModel<double> belief = model;
    belief.tool = tool("/pivot/tool");
    const SimTool belief_tool(belief.tool, belief.friction, coupling, 0.0);
    const double belief_omega0 = angularVelocityFromGripper(v_p.x(), v_p.y(), w_p.z(), theta_before,
                                                            belief.tool.pivotInertia() / belief_tool.coupling());
    const double simulated = final_angle - theta_before;
    const struct {
      const char* what;
      double turn;
    } others[] = {
        {"the beliefs' tool", simulate(belief, theta_before, belief_omega0, d_true).final_angle - theta_before},
        {"no finger offset", simulate(model, theta_before, omega0, d).final_angle - theta_before},
        {"the beliefs' tool, no offset", simulate(belief, theta_before, belief_omega0, d).final_angle - theta_before},
    };
    for (const auto& other : others) {
      ROS_INFO("%s would turn %.4f rad", other.what, other.turn);
      EXPECT_GT(std::abs(other.turn - turn), 0.05 * std::abs(turn)) << other.what << ": the world should differ";
      EXPECT_LT(std::abs(simulated - turn), 0.4 * std::abs(other.turn - turn))
          << "the simulated tool (" << simulated << " rad) is not clearly the world's (" << turn << " rad) rather than "
          << other.what << " (" << other.turn << " rad)";
    }
  }
  if (stop_kind == "abrupt") {
    EXPECT_NEAR(final_angle - theta_before, turn, 0.05 * std::abs(turn));
  } else {
    EXPECT_LT(std::abs(final_angle - theta_before), 0.8 * std::abs(turn));
    EXPECT_GT((final_angle - theta_before) * turn, 0.0) << "same direction, only less";
  }
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_tool"); }
