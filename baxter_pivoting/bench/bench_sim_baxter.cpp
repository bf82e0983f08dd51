// Cost of the simulated Baxter's two loops on this machine: one physics step (both limbs' joint
// controllers and grippers, FK + Jacobian at the pivot, the tool through the dynamics core) and
// one 960x540 camera frame (tag render, noise, motion blur). Prints Markdown for bench/RESULTS.md.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_tool.h"
#include "baxter_pivoting/tag/tag_renderer.h"

using namespace baxter_pivoting;
using Clock = std::chrono::steady_clock;

namespace {
std::string readUrdf() {
  std::string here = __FILE__;
  std::ifstream in(here.substr(0, here.rfind("/bench/")) + "/urdf/baxter_arms.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

int main() {
  const std::string urdf = readUrdf();
  const ArmKinematics left = ArmKinematics::fromUrdf(urdf, "base", "left_gripper");
  const ArmKinematics right = ArmKinematics::fromUrdf(urdf, "base", "right_gripper");
  SimArmConfig cfg;
  cfg.names = left.jointNames();
  cfg.limits = left.limits();
  cfg.max_acceleration.assign(7, 10.0);
  Eigen::VectorXd q0(7);
  q0 << 0.8955, 0.6469, -0.9990, 2.1906, 0.8369, -0.7067, -0.0022;
  SimArm arm_l(cfg, q0);
  cfg.names = right.jointNames();
  SimArm arm_r(cfg, -q0);
  SimGripperConfig gcfg;
  gcfg.start_calibrated = true;
  SimGripper grip_l(gcfg), grip_r(gcfg);
  SimTool tool(ToolParameters{}, FrictionParameters<double>::make(0.00568, 11.976), InertialCoupling::kEq7, 0.0);
  PivotMotionTracker tracker;
  Eigen::Isometry3d gripper_T_pivot = Eigen::Isometry3d::Identity();
  gripper_T_pivot.translation() = Eigen::Vector3d(0, 0, -0.015);
  gripper_T_pivot.linear() = Eigen::Quaterniond(0.5, -0.5, -0.5, -0.5).toRotationMatrix();

  // Physics: 20 s of simulated time at 1 kHz with the arm swinging and the tool sliding.
  const double dt = 1e-3;
  const int steps = 20000;
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    const double now = k * dt;
    if (k % 10 == 0) arm_l.command(kVelocityMode, {"left_s0"}, {k % 2000 < 1000 ? 0.5 : 0.0}, now);
    if (k % 2000 == 1200) grip_l.handle(65538, "go", "{\"position\": 5.5}", now);
    if (k % 2000 == 1900) grip_l.handle(65538, "go", "{\"position\": 0}", now);
    arm_l.step(dt, now, true);
    arm_r.step(dt, now, true);
    grip_l.step(now, true);
    grip_r.step(now, true);
    const Eigen::Isometry3d base_T_pivot = left.forward(arm_l.q()) * gripper_T_pivot;
    const Eigen::Matrix<double, 6, 1> twist = left.jacobianAt(arm_l.q(), gripper_T_pivot) * arm_l.qd();
    tool.step(dt, grip_l.fingerDistance(), tracker.update(base_T_pivot, twist, dt));
  }
  const double physics_us = seconds(t0, Clock::now()) / steps * 1e6;

  // Camera: render, noise, blur, as SimBaxterCamera does.
  PinholeCamera cam;
  cam.fx = cam.fy = 530.0;
  cam.cx = 479.5;
  cam.cy = 269.5;
  TagRenderer renderer(TagAppearance{});
  Eigen::Isometry3d camera_T_tag = Eigen::Isometry3d::Identity();
  camera_T_tag.translation() = Eigen::Vector3d(0.05, 0.0, 0.35);
  cv::RNG rng(1);
  cv::Mat field(cam.height + 64, cam.width + 64, CV_16S);  // the camera's noise field (drawn once)
  rng.fill(field, cv::RNG::NORMAL, 0.0, 2.0);
  const int frames = 60;
  const auto t1 = Clock::now();
  for (int k = 0; k < frames; ++k) {
    camera_T_tag.linear() = Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    cv::Mat img = renderer.render(cam, camera_T_tag, 128), noisy;
    img.convertTo(noisy, CV_16S);
    noisy += field(cv::Rect(rng.uniform(0, 64), rng.uniform(0, 64), img.cols, img.rows));
    noisy.convertTo(img, CV_8U);
  }
  const double frame_ms = seconds(t1, Clock::now()) / frames * 1e3;
  const auto t2 = Clock::now();
  for (int k = 0; k < frames / 4; ++k) {  // 4 sub-frames: the most blur averages
    cv::Mat acc = cv::Mat::zeros(cam.height, cam.width, CV_32F), sub;
    for (int s = 0; s < 4; ++s) {
      camera_T_tag.linear() = Eigen::AngleAxisd(0.005 * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      renderer.render(cam, camera_T_tag, 128).convertTo(sub, CV_32F);
      acc += sub;
    }
  }
  const double blur_ms = seconds(t2, Clock::now()) / (frames / 4) * 1e3;

  std::printf("## Simulated Baxter: cost of the physics and camera loops\n\n");
  std::printf("One physics step = both limbs' controllers and grippers, FK and Jacobian at the pivot, and the tool\n");
  std::printf("through the dynamics core's advance(); one frame = a 960x540 tag render with pixel noise (and with\n");
  std::printf("the worst-case 4-sub-frame motion blur). Single thread, Release build.\n\n");
  std::printf("| loop | cost | rate | share of one core |\n|---|---|---|---|\n");
  std::printf("| physics step | %.1f us | 1000 Hz | %.1f %% |\n", physics_us, physics_us * 1000 * 1e-6 * 100);
  std::printf("| camera frame | %.2f ms | 30 Hz | %.1f %% |\n", frame_ms, frame_ms * 30 * 1e-3 * 100);
  std::printf("| camera frame, max motion blur | %.2f ms | 30 Hz | %.1f %% |\n", blur_ms, blur_ms * 30 * 1e-3 * 100);
  return 0;
}
