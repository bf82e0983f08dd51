// The joints a URDF declares (see urdf_joints.h).
#include "baxter_pivoting/kinematics/urdf_joints.h"

#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

namespace baxter_pivoting {

namespace {

urdf::ModelInterfaceSharedPtr parse(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf_xml.empty() ? nullptr : urdf::parseURDF(urdf_xml);
  if (!model) throw std::invalid_argument("the URDF could not be parsed");
  return model;
}

}  // namespace

std::optional<JointLimits> urdfJointLimits(const std::string& urdf_xml, const std::string& joint) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf_xml);
  const auto it = model->joints_.find(joint);
  if (it == model->joints_.end() || !it->second->limits) return std::nullopt;
  const urdf::Joint& j = *it->second;
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::PRISMATIC) return std::nullopt;
  return JointLimits{j.limits->lower, j.limits->upper, j.limits->velocity};
}

std::set<std::string> urdfJointNames(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf_xml);
  std::set<std::string> names;
  for (const auto& kv : model->joints_) names.insert(kv.first);
  return names;
}

}  // namespace baxter_pivoting
