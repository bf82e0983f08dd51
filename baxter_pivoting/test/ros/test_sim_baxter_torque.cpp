// sim_baxter's TORQUE_MODE on Baxter's interface, streamed the way Rethink's joint_torque_springs.py
// streams it (a command for all seven joints every cycle, a command timeout of some missed cycles,
// the robot's enabled state watched): a torque step moves the joints as the arm's dynamics say,
// spring-like torques hold the arm near its start angles, silence returns the arm to position mode
// holding, and suppress_gravity_compensation lets it sag. C++ rather than Python: the expected
// motion needs the joint-space inertia M(q) (ArmDynamics), and the test machine has no numpy.
#include <Eigen/Cholesky>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>

#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

namespace {
constexpr double kRate = 500.0;  // Hz, the command stream (joint_torque_springs' default is 1 kHz)
// s: joint_torque_springs sets 20 missed cycles; 50 here, so that a scheduling stall of the loaded
// test machine does not end torque mode in the middle of a measurement.
constexpr double kCommandTimeout = 50.0 / kRate;
constexpr double kDamping = 0.7;  // N m s/rad, urdf/baxter_arms.urdf's <dynamics damping> (SimArmConfig)
constexpr int kS0 = 0, kS1 = 1, kE1 = 3, kW2 = 6;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// joint_torque_springs.py's defaults, s0 ... w2.
const double kSpring[7] = {10.0, 15.0, 5.0, 5.0, 3.0, 2.0, 1.5};  // N m/rad
constexpr double kSpringDamping = 0.1;                            // N m s/rad
}  // namespace

class SimTorqueTest : public SimBaxterFixture {
 protected:
  void SetUp() override {
    SimBaxterFixture::SetUp();
    if (HasFatalFailure()) return;
    std::string urdf;
    ASSERT_TRUE(nh_.getParam("/robot_description", urdf));
    dynamics_ = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(urdf, "base", side_ + "_gripper"));
    const std::string arm = "/robot/limb/" + side_ + "/";
    timeout_pub_ = nh_.advertise<std_msgs::Float64>(arm + "joint_command_timeout", 1, true);
    suppress_pub_ = nh_.advertise<std_msgs::Empty>(arm + "suppress_gravity_compensation", 10);
    ASSERT_TRUE(waitFor([&] { return timeout_pub_.getNumSubscribers() > 0 && suppress_pub_.getNumSubscribers() > 0; },
                        5.0));
    std_msgs::Float64 timeout;
    timeout.data = kCommandTimeout;
    timeout_pub_.publish(timeout);
    sleep(0.1);
  }

  /// Streams TORQUE_MODE at kRate for `duration` s, the torques tau(q, qd) from the latest joint
  /// states, optionally suppressing gravity compensation at 100 Hz; false if the robot was
  /// disabled meanwhile (joint_torque_springs stops then). *start: wall time of the first command.
  bool stream(const std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)>& tau,
              double duration, bool suppress = false, ros::WallTime* start = nullptr) {
    JointCommand c;
    c.mode = JointCommand::TORQUE_MODE;
    c.names = kinematics_->jointNames();
    ros::WallRate rate(kRate);
    const ros::WallTime begin = ros::WallTime::now();
    if (start) *start = begin;
    for (int cycle = 0; ros::ok() && ros::WallTime::now() - begin < ros::WallDuration(duration); ++cycle) {
      if (!robot().enabled) return false;
      const Eigen::VectorXd t = tau(q(), qd());
      c.command.assign(t.data(), t.data() + t.size());
      command_pub_.publish(c);
      if (suppress && cycle % static_cast<int>(kRate / 100.0) == 0) suppress_pub_.publish(std_msgs::Empty());
      rate.sleep();
    }
    return true;
  }
  static Eigen::VectorXd unit(int joint, double value) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(7);
    t[joint] = value;
    return t;
  }
  /// Waits until the arm reports exactly zero velocities (position mode, holding).
  bool waitStill(double timeout) {
    return waitFor([&] {
      for (const double v : joints_.velocity) if (v != 0.0) return false;
      return !joints_.velocity.empty();
    }, timeout);
  }
  /// The latest joint state sample with its stamp (s).
  std::pair<double, Eigen::VectorXd> latestSample(Eigen::VectorXd* velocity) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = joints_by_stamp_.rbegin();
    if (velocity) *velocity = qd_by_stamp_.at(it->first);
    return *it;
  }
  /// The arm's response to a constant torque from rest by the linear model M(q0) qdd = tau - b qd
  /// (gravity compensated; the Coriolis terms and the change of M are second order over these
  /// short, slow moves), integrated finely: *q and *qd after `t` s.
  void predict(const Eigen::VectorXd& q0, const Eigen::VectorXd& tau, double t, Eigen::VectorXd* dq,
               Eigen::VectorXd* qd) const {
    const Eigen::MatrixXd m = dynamics_->massMatrix(q0);
    const double h = 1e-5;
    Eigen::MatrixXd a = m;
    a.diagonal().array() += h * kDamping;
    const auto solver = a.ldlt();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(7), x = Eigen::VectorXd::Zero(7);
    for (double s = 0.0; s < t; s += h) {
      const Eigen::VectorXd v_new = solver.solve(m * v + h * tau);
      x += 0.5 * (v + v_new) * h;
      v = v_new;
    }
    *dq = x;
    *qd = v;
  }
  /// A torque step from rest for `duration` s; checks the joints against predict() at the last
  /// joint state inside the stream. `tolerance`: of the predicted displacement of `joint`.
  void checkStep(int joint, double torque, double duration, double tolerance) {
    ASSERT_TRUE(waitStill(3.0)) << "not at rest before the step";
    const Eigen::VectorXd q0 = q();
    const Eigen::VectorXd tau = unit(joint, torque);
    ros::WallTime start;
    ASSERT_TRUE(stream([&](const Eigen::VectorXd&, const Eigen::VectorXd&) { return tau; }, duration, false, &start));
    Eigen::VectorXd v;
    const auto sample = latestSample(&v);  // stamped inside the stream: the torque still on
    const double elapsed = sample.first - start.toSec();
    ASSERT_GT(elapsed, 0.5 * duration);
    Eigen::VectorXd dq_model, v_model;
    predict(q0, tau, elapsed, &dq_model, &v_model);
    const Eigen::VectorXd dq = sample.second - q0;
    std::printf("sim_torque: %.2f N m on joint %d for %.3f s: moved %.5f rad (model %.5f), %.4f rad/s (model %.4f)\n",
                torque, joint, elapsed, dq[joint], dq_model[joint], v[joint], v_model[joint]);
    EXPECT_NEAR(dq[joint], dq_model[joint], tolerance * std::abs(dq_model[joint]));
    EXPECT_NEAR(v[joint], v_model[joint], tolerance * std::abs(v_model[joint]));
    for (int i = 0; i < 7; ++i) {
      if (i == joint) continue;
      EXPECT_NEAR(dq[i], dq_model[i], 0.3 * std::abs(dq_model[i]) + 2e-3) << "joint " << i << " (coupled through M)";
    }
    ASSERT_TRUE(waitStill(1.0)) << "the command timeout did not stop the arm";
  }

  std::unique_ptr<ArmDynamics> dynamics_;
  ros::Publisher timeout_pub_, suppress_pub_;
};

TEST_F(SimTorqueTest, TorqueStepOnW2MovesAsTheDynamicsSay) {
  // w2 turns the hand alone: 0.9e-3 kg m^2 against 0.7 N m s/rad, so within ~1 ms it turns at
  // tau / b, and its angle after 0.15 s is (tau / b) (t - M/b): the damping's, not 0.5 a t^2.
  checkStep(kW2, 0.2, 0.15, 0.12);
}

TEST_F(SimTorqueTest, TorqueStepOnS0MovesAsTheMassMatrixSays) {
  // s0 turns the whole arm: M/b of ~3 s, so over 0.2 s the angle is ~0.5 (M^-1 tau) t^2.
  checkStep(kS0, 2.0, 0.2, 0.12);
}

TEST_F(SimTorqueTest, SpringsHoldTheArmNearItsStartAngles) {
  ASSERT_TRUE(waitStill(3.0));
  const Eigen::VectorXd start = q();
  double push = 0.3;  // N m on w2 for the first 0.4 s, as a hand would push the wrist
  auto springs = [&](const Eigen::VectorXd& qn, const Eigen::VectorXd& vn) {
    Eigen::VectorXd t(7);
    for (int i = 0; i < 7; ++i) t[i] = kSpring[i] * (start[i] - qn[i]) - kSpringDamping * vn[i];
    t[kW2] += push;
    return t;
  };
  ASSERT_TRUE(stream(springs, 0.4)) << "the robot disabled itself";
  const double pushed = q()[kW2] - start[kW2];
  EXPECT_GT(pushed, 0.05) << "the push did not turn w2 against its 1.5 N m/rad spring";
  EXPECT_LT(pushed, 0.3 / kSpring[kW2] + 0.01) << "beyond the spring's equilibrium";
  push = 0.0;
  ASSERT_TRUE(stream(springs, 2.0)) << "the robot disabled itself";
  const Eigen::VectorXd off = q() - start;
  std::printf("sim_torque: springs: w2 pushed %.4f rad, %.4f rad from the start angles 2 s after\n", pushed,
              off.cwiseAbs().maxCoeff());
  for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(off[i]), 0.02) << "joint " << i;
  EXPECT_TRUE(robot().enabled);
}

TEST_F(SimTorqueTest, SilenceReturnsTheArmToPositionModeHolding) {
  ASSERT_TRUE(waitStill(3.0));
  ASSERT_TRUE(stream([&](const Eigen::VectorXd&, const Eigen::VectorXd&) { return unit(kW2, 0.3); }, 0.2));
  const ros::WallTime last = ros::WallTime::now();
  ASSERT_GT(qd()[kW2], 0.2) << "w2 turning at ~0.3 / 0.7 rad/s";
  // Within the timeout and the stop (w2 at 450 rad/s^2: 1 ms), and a joint-state period or two.
  EXPECT_TRUE(waitStill(0.5)) << "joint velocities not 0 within 0.5 s of the last torque command";
  const double stopped_after = (ros::WallTime::now() - last).toSec();
  std::printf("sim_torque: still %.3f s after the last command (timeout %.3f s)\n", stopped_after, kCommandTimeout);
  EXPECT_GT(stopped_after, kCommandTimeout * 0.5) << "stopped long before the command timeout";
  const Eigen::VectorXd held = q();
  sleep(0.5);
  EXPECT_NEAR((q() - held).norm(), 0.0, 1e-12) << "holds position after the timeout";
  EXPECT_TRUE(robot().enabled) << "the sim falls back to position mode rather than disabling";
}

TEST_F(SimTorqueTest, SuppressedGravityCompensationLetsTheArmSag) {
  // Last: it leaves the arm where it fell.
  ASSERT_TRUE(waitStill(3.0));
  const Eigen::VectorXd q0 = q();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  // Compensated, zero torque holds still ...
  ASSERT_TRUE(stream([&](const Eigen::VectorXd&, const Eigen::VectorXd&) { return zero; }, 0.3));
  EXPECT_LT((q() - q0).cwiseAbs().maxCoeff(), 1e-6);
  // ... suppressed, the arm falls: initially along -M^-1 g (shoulder s1 down, elbow e1 opening).
  const Eigen::VectorXd fall = -dynamics_->massMatrix(q0).ldlt().solve(dynamics_->gravityTorques(q0, kGravity));
  ASSERT_TRUE(stream([&](const Eigen::VectorXd&, const Eigen::VectorXd&) { return zero; }, 0.1, true));
  const Eigen::VectorXd dq = q() - q0;
  std::printf("sim_torque: sag in 0.1 s: s1 %.4f rad, e1 %.4f rad; potential energy %.3f -> %.3f J\n", dq[kS1],
              dq[kE1], dynamics_->potentialEnergy(q0, kGravity), dynamics_->potentialEnergy(q(), kGravity));
  EXPECT_GT(dq[kS1] * fall[kS1], 0.0);
  EXPECT_GT(std::abs(dq[kS1]), 0.02);
  EXPECT_GT(dq[kE1] * fall[kE1], 0.0);
  EXPECT_LT(dynamics_->potentialEnergy(q(), kGravity), dynamics_->potentialEnergy(q0, kGravity) - 0.1);
  // Silence: the command timeout stops the arm and it holds there.
  EXPECT_TRUE(waitStill(1.0));
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_torque"); }
