// The joints a URDF declares (see urdf_joints.h).
#include "baxter_pivoting/kinematics/urdf_joints.h"

#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

namespace baxter_pivoting {

std::set<std::string> urdfJointNames(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf_xml.empty() ? nullptr : urdf::parseURDF(urdf_xml);
  if (!model) throw std::invalid_argument("the URDF could not be parsed");
  std::set<std::string> names;
  for (const auto& kv : model->joints_) names.insert(kv.first);
  return names;
}

}  // namespace baxter_pivoting
