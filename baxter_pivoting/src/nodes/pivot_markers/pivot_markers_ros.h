// Node `pivot_markers`: what rviz shows of the pivot, in the pivot frame (viz/pivot_scene.h):
//  - ns "tool": the tool's body at the measured angle (/pivot/tool_angle; removed while the tag is
//    not detected), and ns "true_tool" at the simulator's true angle (/pivot/sim/true_angle, when
//    it publishes: the simulator only);
//  - ns "goal": the goal region (target +- tolerance of the last plan, /pivot/planned) as a sector;
//  - ns "landing": the landing the planner predicts for the planned action, as a ray;
//  - ns "friction": the friction estimate (/pivot/friction) with one standard deviation, as text.
// Published as one visualization_msgs/MarkerArray on /pivot/markers at ~rate.
#pragma once

#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <visualization_msgs/MarkerArray.h>

#include <mutex>
#include <optional>
#include <string>

#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/PlanAnswered.h"
#include "baxter_pivoting/ToolAngle.h"
#include "baxter_pivoting/viz/pivot_scene.h"

namespace baxter_pivoting {

class PivotMarkers {
 public:
  /// Reads the parameters (the pivot frame and tool radius from /pivot, ~rate, ~true_angle_timeout);
  /// throws ParameterError naming a missing or invalid one.
  PivotMarkers(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onToolAngle(const ToolAngle::ConstPtr& msg);
  void onTrueAngle(const std_msgs::Float64::ConstPtr& msg);
  void onPlanned(const PlanAnswered::ConstPtr& msg);
  void onFriction(const FrictionEstimate::ConstPtr& msg);
  void publish(const ros::TimerEvent&);
  visualization_msgs::Marker base(const std::string& ns, int type, const ros::Time& stamp) const;

  std::string frame_;
  ToolDrawing drawing_;
  double true_angle_timeout_ = 1.0;  ///< s without /pivot/sim/true_angle before its marker goes

  std::mutex mutex_;
  std::optional<ToolAngle> tool_angle_;
  std::optional<double> true_angle_;
  ros::Time true_angle_stamp_;
  std::optional<PlanAnswered> planned_;
  std::optional<FrictionEstimate> friction_;

  ros::Subscriber tool_sub_, true_sub_, planned_sub_, friction_sub_;
  ros::Publisher markers_pub_;
  ros::Timer timer_;
};

}  // namespace baxter_pivoting
