// sim_baxter's arm on Baxter's interface: velocity commands move the joints and the endpoint as the
// kinematics predict, the command timeout stops the arm, limits hold, bad commands and a disabled
// robot move nothing.
#include <std_msgs/Bool.h>
#include <std_msgs/UInt16.h>

#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

namespace {
Eigen::VectorXd vec7(double a, double b, double c, double d, double e, double f, double g) {
  Eigen::VectorXd v(7);
  v << a, b, c, d, e, f, g;
  return v;
}
}  // namespace

class SimArmTest : public SimBaxterFixture {
 protected:
  // Publishes v at 100 Hz for `duration` s (as an executor does).
  void drive(const Eigen::VectorXd& v, double duration) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(duration);
    while (ros::WallTime::now() < end) {
      sendVelocities(v);
      sleep(0.01);
    }
  }
  bool still(double tolerance = 1e-9) { return qd().cwiseAbs().maxCoeff() <= tolerance; }
};

TEST_F(SimArmTest, VelocityCommandMovesJointsAndEndpointAsKinematicsPredict) {
  const Eigen::VectorXd v = vec7(0.1, -0.08, 0.1, 0.12, 0.2, -0.2, 0.3);
  const Eigen::VectorXd q0 = q();
  drive(v, 0.3);
  // At speed: the reported velocities are the commanded ones (noise is off in this test).
  EXPECT_NEAR((qd() - v).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  drive(v, 0.3);
  // Every endpoint_state matches FK and J qd of the joint_states with the same stamp.
  std::vector<EndpointState> endpoints;
  std::map<double, Eigen::VectorXd> qs, qds;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints = endpoints_;
    qs = joints_by_stamp_;
    qds = qd_by_stamp_;
  }
  int matched = 0, moving = 0;
  for (const auto& ep : endpoints) {
    const auto it = qs.find(ep.header.stamp.toSec());
    if (it == qs.end()) continue;
    ++matched;
    const Eigen::Isometry3d fk = kinematics_->forward(it->second);
    EXPECT_NEAR(fk.translation().x(), ep.pose.position.x, 1e-9);
    EXPECT_NEAR(fk.translation().y(), ep.pose.position.y, 1e-9);
    EXPECT_NEAR(fk.translation().z(), ep.pose.position.z, 1e-9);
    const Eigen::Quaterniond qf(fk.linear());
    const Eigen::Quaterniond qe(ep.pose.orientation.w, ep.pose.orientation.x, ep.pose.orientation.y, ep.pose.orientation.z);
    EXPECT_NEAR(std::abs(qf.dot(qe)), 1.0, 1e-9);
    const Eigen::Matrix<double, 6, 1> twist = kinematics_->jacobian(it->second) * qds.at(it->first);
    EXPECT_NEAR(twist[0], ep.twist.linear.x, 1e-9);
    EXPECT_NEAR(twist[1], ep.twist.linear.y, 1e-9);
    EXPECT_NEAR(twist[2], ep.twist.linear.z, 1e-9);
    EXPECT_NEAR(twist[5], ep.twist.angular.z, 1e-9);
    if (std::abs(ep.twist.linear.x) + std::abs(ep.twist.linear.y) + std::abs(ep.twist.linear.z) > 0.01) ++moving;
  }
  EXPECT_GT(matched, 30);
  EXPECT_GT(moving, 30) << "the endpoint twist is filled while the arm moves";
  // The joints moved in the commanded directions, by roughly v times the 0.6 s driven.
  const Eigen::VectorXd dq = q() - q0;
  for (int i = 0; i < 7; ++i) {
    EXPECT_GT(dq[i] / v[i], 0.3) << "joint " << i;
    EXPECT_LT(dq[i] / v[i], 1.0) << "joint " << i;
  }
  // The joint angles are the integral of the reported velocities (trapezoid over the stamps).
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(7);
  for (auto it = std::next(qds.begin()); it != qds.end(); ++it) {
    const auto prev = std::prev(it);
    integral += 0.5 * (it->second + prev->second) * (it->first - prev->first);
  }
  const Eigen::VectorXd travelled = qs.rbegin()->second - qs.begin()->second;
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(integral[i], travelled[i], 0.1 * std::abs(travelled[i])) << "joint " << i;
  sleep(0.5);  // the timeout stops it before the next test
}

TEST_F(SimArmTest, SilenceLongerThanTheTimeoutStopsTheArm) {
  const Eigen::VectorXd v = vec7(-0.1, 0.08, -0.1, -0.12, -0.2, 0.2, -0.3);
  drive(v, 0.3);
  ASSERT_GT(qd().cwiseAbs().maxCoeff(), 0.05);
  const ros::WallTime last = ros::WallTime::now();
  // Still moving inside the 0.2 s timeout ...
  sleep(0.1);
  EXPECT_GT(qd().cwiseAbs().maxCoeff(), 0.05) << "stopped before the timeout";
  // ... stopped (finite deceleration: < 0.05 s at 10 rad/s^2) soon after it.
  bool stopped = false;
  while (!stopped && ros::WallTime::now() - last < ros::WallDuration(1.0)) {
    stopped = still();
    sleep(0.005);
  }
  EXPECT_TRUE(stopped);
  EXPECT_GT((ros::WallTime::now() - last).toSec(), 0.2);
  const Eigen::VectorXd held = q();
  sleep(0.5);
  EXPECT_NEAR((q() - held).norm(), 0.0, 1e-12) << "holds position after the timeout";
}

TEST_F(SimArmTest, BadCommandsMoveNothing) {
  sleep(0.4);
  ASSERT_TRUE(still());
  const Eigen::VectorXd q0 = q();
  std::vector<JointCommand> bad(5);
  bad[0].mode = JointCommand::VELOCITY_MODE;  // wrong length
  bad[0].names = kinematics_->jointNames();
  bad[0].command = {0.3, 0.3};
  bad[1] = bad[0];  // NaN
  bad[1].command.assign(7, 0.3);
  bad[1].command[3] = NAN;
  bad[2] = bad[1];  // unknown joint
  bad[2].command[3] = 0.3;
  bad[2].names[3] = "left_elbow_of_nowhere";
  bad[3] = bad[1];  // the other limb's joints on this limb's topic
  bad[3].command[3] = 0.3;
  for (auto& n : bad[3].names) n = (side_ == "left" ? "right" : "left") + n.substr(n.find('_'));
  bad[4] = bad[1];  // an unknown mode (TORQUE_MODE is simulated: rostest sim_torque)
  bad[4].command[3] = 0.3;
  bad[4].mode = 7;
  for (int k = 0; k < 30; ++k) {
    for (const auto& c : bad) command_pub_.publish(c);
    sleep(0.01);
  }
  sleep(0.1);
  EXPECT_NEAR((q() - q0).norm(), 0.0, 1e-12);
  EXPECT_TRUE(still());
}

TEST_F(SimArmTest, DisabledRobotMovesNothing) {
  ros::Publisher enable = nh_.advertise<std_msgs::Bool>("/robot/set_super_enable", 1);
  ASSERT_TRUE(waitFor([&] { return enable.getNumSubscribers() > 0; }, 5.0));
  std_msgs::Bool off;
  off.data = false;
  enable.publish(off);
  ASSERT_TRUE(waitFor([&] { return !robot_.enabled; }, 2.0));
  const Eigen::VectorXd q0 = q();
  drive(vec7(0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2), 0.3);
  EXPECT_NEAR((q() - q0).norm(), 0.0, 1e-12);
  std_msgs::Bool on;
  on.data = true;
  enable.publish(on);
  ASSERT_TRUE(waitFor([&] { return robot_.enabled; }, 2.0));
  drive(vec7(0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), 0.2);
  EXPECT_GT(std::abs(q()[0] - q0[0]), 0.01) << "moves again once enabled";
  sleep(0.5);
}

TEST_F(SimArmTest, JointStatePublishRateIsSettable) {
  ros::Publisher rate = nh_.advertise<std_msgs::UInt16>("/robot/joint_state_publish_rate", 1, true);
  // Median spacing of the last joint_states stamps (robust to scheduling hiccups).
  auto median_spacing = [&] {
    std::vector<double> stamps, gaps;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& kv : joints_by_stamp_) stamps.push_back(kv.first);
    }
    for (std::size_t i = stamps.size() > 101 ? stamps.size() - 101 : 1; i < stamps.size(); ++i)
      gaps.push_back(stamps[i] - stamps[i - 1]);
    std::sort(gaps.begin(), gaps.end());
    return gaps.empty() ? NAN : gaps[gaps.size() / 2];
  };
  sleep(1.1);
  EXPECT_NEAR(median_spacing(), 0.01, 0.002) << "100 Hz by default";
  std_msgs::UInt16 msg;
  msg.data = 0;  // invalid: ignored
  rate.publish(msg);
  sleep(0.3);
  msg.data = 500;
  rate.publish(msg);
  sleep(0.6);
  EXPECT_NEAR(median_spacing(), 0.002, 0.0008) << "raised to 500 Hz, as joint_velocity_wobbler does";
  msg.data = 100;
  rate.publish(msg);
  sleep(1.1);
  EXPECT_NEAR(median_spacing(), 0.01, 0.002);
}

TEST_F(SimArmTest, LimitsAreNeverExceeded) {
  const auto& limits = kinematics_->limits();
  // Drive w1 and e1 into their upper limits at full speed for long enough to reach them.
  const Eigen::VectorXd v = vec7(0.0, 0.0, 0.0, 1.5, 0.0, 4.0, 0.0);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(3.0);
  double max_e1 = -1e9, max_w1 = -1e9, max_speed = 0.0;
  while (ros::WallTime::now() < end) {
    sendVelocities(v);
    sleep(0.01);
    const Eigen::VectorXd qn = q(), vn = qd();
    max_e1 = std::max(max_e1, qn[3]);
    max_w1 = std::max(max_w1, qn[5]);
    for (int i = 0; i < 7; ++i) max_speed = std::max(max_speed, std::abs(vn[i]) / limits[i].velocity);
  }
  EXPECT_LE(max_e1, limits[3].upper);
  EXPECT_LE(max_w1, limits[5].upper);
  EXPECT_DOUBLE_EQ(q()[3], limits[3].upper);
  EXPECT_DOUBLE_EQ(q()[5], limits[5].upper);
  EXPECT_LE(max_speed, 1.0);
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_arm"); }
