// The planner node's wrapper: parameters in, /pivot/plan requests <-> PivotPlanner, friction
// estimates from /pivot/friction into the planner; every answered plan out on /pivot/planned
// (latched, for viewers); the velocity envelope per grasp on /pivot/velocity_envelope, the one table
// the executor drives stage 1 by.
#pragma once

#include <ros/ros.h>

#include <memory>

#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/GetVelocityEnvelope.h"
#include "baxter_pivoting/PlanPivot.h"
#include "baxter_pivoting/PlanAnswered.h"
#include "baxter_pivoting/planner/grasp_planners.h"

namespace baxter_pivoting {

class PlannerRos {
 public:
  /// Reads every parameter once; throws ParameterError naming a missing, invalid or unknown one.
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  /// The arm's velocity envelope for the configured tool (ros/envelope_params.h) at the executor's
  /// start pose (/pivot/start_pose/<side>), with `radius` > 0 for a measured grasp's r; empty (the
  /// grid alone) when /pivot/envelope/enabled is not set, as for the planner on its own.
  static VelocityEnvelope loadEnvelope(const ros::NodeHandle& nh, double radius = 0.0);
  bool onPlan(PlanPivot::Request& req, PlanPivot::Response& res);
  /// /pivot/velocity_envelope: the table the plans for a grasp lie within, for the executor.
  bool onEnvelope(GetVelocityEnvelope::Request& req, GetVelocityEnvelope::Response& res);
  void onFriction(const FrictionEstimate::ConstPtr& msg);

  std::unique_ptr<GraspPlanners> planner_;  // one per grasp a request names
  double static_friction_ = 0.0;  // tool/static_friction: 0 = equal to xi
  double tolerance_ = 0.0;        // rad, the configured delta: a request's tolerance 0
  double configured_radius_ = 0.0;  // m, tool/radius
  ros::ServiceServer service_, envelope_service_;
  ros::Publisher planned_pub_;
  ros::Subscriber friction_sub_;
};

}  // namespace baxter_pivoting
