// The executor's grasp ports (pivot_session.h): the gripper's rests on the tool for the d0 fit, and
// the grasp the session settles on, which drives stage 1 (its lever, the envelope) and goes out on
// /pivot/grasp.
#include "executor_ros.h"

#include "baxter_pivoting/Grasp.h"
#include "baxter_pivoting/util/format.h"
#include "executor_core_settings.h"

namespace baxter_pivoting {

std::vector<ContactSample> PivotExecutor::takeContactSamples() {
  std::vector<ContactSample> rests = arm_.takeGripperRests();
  for (ContactSample& c : rests) c.distance = settings_.gripper_mapping.distanceFromPercent(c.distance);
  return rests;
}

VelocityEnvelope PivotExecutor::useGrasp(const GraspState& grasp) {
  if (envelope_.empty() || grasp.radius != envelope_radius_) {
    envelope_ = fetchEnvelope(grasp.radius);
    envelope_radius_ = grasp.radius;
    stages_.useRadius(grasp.radius);
    ROS_INFO("executor: the planner's velocity envelope for r %.4f m over %zu tool angles (at least %.2f rad/s towards "
             "larger, %.2f towards smaller angles)", grasp.radius, envelope_.angles().size(), envelope_.minimum(1.0),
             envelope_.minimum(-1.0));
  }
  publishGrasp(grasp);
  return envelope_;
}

void PivotExecutor::publishGrasp(const GraspState& g) {
  Grasp msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = settings_.pivot_frame;
  msg.radius = g.radius;
  msg.radius_sigma = g.radius_sigma;
  msg.radius_source = g.radius_measured ? "measured" : "configured";
  msg.d0 = g.d0;
  msg.d0_sigma = g.d0_sigma;
  msg.d0_source = g.d0_measured ? "measured" : "configured";
  msg.measured_radius = g.measured_radius;
  msg.measured_d0 = g.measured_d0;
  msg.finger_sigma = g.finger_sigma;
  msg.message = g.message;
  grasp_pub_.publish(msg);
}

}  // namespace baxter_pivoting
