// executor: the /pivot/pivot action server (Algorithm 1 on Baxter's interface).
// Reads its settings once (config/executor.yaml as private parameters, refusing keys it does not
// know; the shared tool in /pivot), builds the arm's kinematics from /robot_description and
// serves goals until shutdown.
#include <ros/ros.h>

#include <stdexcept>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/ros/params.h"
#include "executor_ros.h"
#include "executor_settings.h"
#include "baxter_pivoting/util/format.h"

namespace {
baxter_pivoting::ArmKinematics loadKinematics(const ros::NodeHandle& nh, const baxter_pivoting::ExecutorSettings& s) {
  std::string urdf;
  const double wait = 10.0;
  // robot_description is set by the launch file before nodes start; allow a slow parameter server.
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait);
  while (!nh.getParam("/robot_description", urdf)) {
    if (ros::WallTime::now() > until || !ros::ok()) throw std::runtime_error("missing parameter /robot_description");
    ros::WallDuration(0.1).sleep();
  }
  auto kinematics = baxter_pivoting::ArmKinematics::fromUrdf(urdf, s.base_frame, s.tip_link);
  if (static_cast<long>(kinematics.jointNames().size()) != s.start_pose.size())
    throw std::runtime_error("the chain " + s.base_frame + " -> " + s.tip_link + " has " +
                             baxter_pivoting::formatNumber(kinematics.jointNames().size()) + " joints but start_pose lists " +
                             baxter_pivoting::formatNumber(s.start_pose.size()));
  const auto& limits = kinematics.limits();
  for (size_t i = 0; i < limits.size(); ++i) {
    const double q = s.start_pose[static_cast<long>(i)];
    if (q < limits[i].lower || q > limits[i].upper)
      throw std::runtime_error("parameter /pivot/start_pose/" + s.side + ": " + kinematics.jointNames()[i] + " = " +
                               baxter_pivoting::formatNumber(q) + " is outside its limits");
  }
  return kinematics;
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "executor");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    baxter_pivoting::ParamReader private_params(pnh);
    const auto settings = baxter_pivoting::loadExecutorSettings(nh, private_params);
    // A private key nothing read is a typo or a stale setting: refuse it rather than run without it.
    private_params.refuseUnknownKeys();
    auto kinematics = loadKinematics(nh, settings);
    // Callbacks (joint states, cancel, the second goal's rejection) must run while a goal's
    // thread waits or commands.
    ros::AsyncSpinner spinner(4);
    spinner.start();
    baxter_pivoting::PivotExecutor executor(nh, settings, std::move(kinematics));
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("executor: %s", e.what());
    return 1;
  }
  return 0;
}
