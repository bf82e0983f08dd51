// Node `pivot_markers` (see pivot_markers_ros.h).
#include "pivot_markers_ros.h"

#include <cmath>

#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {
namespace {

geometry_msgs::Point point(const Eigen::Vector3d& p) {
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

std_msgs::ColorRGBA color(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

}  // namespace

PivotMarkers::PivotMarkers(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  frame_ = requireParam<std::string>(nh, "pivot_frame");
  // The bar is drawn 2 r long: the centre of mass mid-bar, as for the paper's tool.
  drawing_.length = 2.0 * requireParamInRange(nh, "tool/radius", 1e-4, 1.0);
  const double rate = requireParamInRange(pnh, "rate", 0.1, 100.0);
  true_angle_timeout_ = requireParamInRange(pnh, "true_angle_timeout", 0.01, 60.0);
  tool_sub_ = nh.subscribe("tool_angle", 10, &PivotMarkers::onToolAngle, this);
  true_sub_ = nh.subscribe("sim/true_angle", 10, &PivotMarkers::onTrueAngle, this);
  planned_sub_ = nh.subscribe("planned", 1, &PivotMarkers::onPlanned, this);
  friction_sub_ = nh.subscribe("friction", 1, &PivotMarkers::onFriction, this);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 1);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &PivotMarkers::publish, this);
}

void PivotMarkers::onToolAngle(const ToolAngle::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  tool_angle_ = *msg;
}

void PivotMarkers::onTrueAngle(const std_msgs::Float64::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(msg->data)) return;
  true_angle_ = msg->data;
  true_angle_stamp_ = ros::Time::now();
}

void PivotMarkers::onPlanned(const PlanAnswered::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  planned_ = *msg;
}

void PivotMarkers::onFriction(const FrictionEstimate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  friction_ = *msg;
}

visualization_msgs::Marker PivotMarkers::base(const std::string& ns, int type, const ros::Time& stamp) const {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

void PivotMarkers::publish(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  visualization_msgs::MarkerArray out;
  std::lock_guard<std::mutex> lock(mutex_);
  // A body per angle known; a marker whose data is gone (undetected tag, a silent simulator) is
  // deleted, so rviz never shows a stale tool.
  auto body = [&](const std::string& ns, const std::optional<double>& angle, const std_msgs::ColorRGBA& c) {
    visualization_msgs::Marker m = base(ns, visualization_msgs::Marker::LINE_STRIP, now);
    if (!angle) {
      m.action = visualization_msgs::Marker::DELETE;
    } else {
      m.scale.x = 0.003;
      m.color = c;
      for (const Eigen::Vector3d& p : toolOutline(*angle, drawing_)) m.points.push_back(point(p));
      m.points.push_back(m.points.front());  // closed
    }
    out.markers.push_back(m);
  };
  const bool measured = tool_angle_ && tool_angle_->detected && std::isfinite(tool_angle_->angle);
  body("tool", measured ? std::optional<double>(tool_angle_->angle) : std::nullopt, color(0.1f, 0.3f, 1.0f, 1.0f));
  const bool fresh = true_angle_ && (now - true_angle_stamp_).toSec() <= true_angle_timeout_;
  body("true_tool", fresh ? true_angle_ : std::nullopt, color(0.1f, 0.8f, 0.2f, 0.8f));

  if (planned_ && std::isfinite(planned_->target_angle) && std::isfinite(planned_->tolerance)) {
    visualization_msgs::Marker goal = base("goal", visualization_msgs::Marker::TRIANGLE_LIST, now);
    goal.color = color(0.2f, 0.9f, 0.2f, 0.35f);
    for (const Eigen::Vector3d& p :
         sectorTriangles(planned_->target_angle - planned_->tolerance, planned_->target_angle + planned_->tolerance,
                         drawing_.length))
      goal.points.push_back(point(p));
    out.markers.push_back(goal);
    visualization_msgs::Marker landing = base("landing", visualization_msgs::Marker::LINE_LIST, now);
    if (planned_->success && std::isfinite(planned_->predicted_angle)) {
      landing.scale.x = 0.002;
      landing.color = color(1.0f, 0.5f, 0.0f, 1.0f);
      landing.points.push_back(point(Eigen::Vector3d::Zero()));
      landing.points.push_back(point(rayEnd(planned_->predicted_angle, 1.1 * drawing_.length)));
    } else {
      landing.action = visualization_msgs::Marker::DELETE;
    }
    out.markers.push_back(landing);
  }
  if (friction_) {
    visualization_msgs::Marker text = base("friction", visualization_msgs::Marker::TEXT_VIEW_FACING, now);
    text.pose.position.z = 0.08;
    text.scale.z = 0.015;
    text.color = color(1.0f, 1.0f, 1.0f, 1.0f);
    text.text = frictionText(friction_->mu, friction_->xi, friction_->covariance[0], friction_->covariance[3],
                             friction_->identified, friction_->observations_used);
    out.markers.push_back(text);
  }
  markers_pub_.publish(out);
}

}  // namespace baxter_pivoting
