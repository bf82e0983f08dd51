// The chain of a URDF (see urdf_chain.h).
#include "urdf_chain.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace baxter_pivoting {

void requireJointVector(const Eigen::VectorXd& v, int dof, const std::string& who, const char* what) {
  if (v.size() != dof) {
    std::ostringstream os;
    os << who << ": " << what << " has " << v.size() << " entries, the chain has " << dof << " joints";
    throw std::invalid_argument(os.str());
  }
  if (!v.allFinite()) throw std::invalid_argument(who + ": " + what + " is not finite");
}

Eigen::Isometry3d poseToEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

RigidBodyInertia linkInertia(const urdf::Link& link) {
  RigidBodyInertia b;
  if (!link.inertial) return b;
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d t = poseToEigen(in.origin);
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  b.mass = in.mass;
  b.com = Eigen::Vector3d::Zero();
  b.inertia = i;
  return b.transformed(t);
}

UrdfChain parseUrdfChain(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
                         const std::string& who) {
  const auto invalid = [&](const std::string& what) { return std::invalid_argument(who + ": " + what); };
  if (urdf_xml.empty()) throw invalid("empty URDF");
  UrdfChain chain;
  chain.model = urdf::parseURDF(urdf_xml);
  if (!chain.model) throw invalid("the URDF could not be parsed");
  if (!chain.model->getLink(base_link)) throw invalid("no link '" + base_link + "' in the URDF");
  urdf::LinkConstSharedPtr link = chain.model->getLink(tip_link);
  if (!link) throw invalid("no link '" + tip_link + "' in the URDF");
  while (link->name != base_link) {
    if (!link->parent_joint || !link->getParent()) throw invalid("link '" + tip_link + "' is not below '" + base_link + "'");
    chain.joints.push_back(link->parent_joint);
    link = link->getParent();
  }
  std::reverse(chain.joints.begin(), chain.joints.end());
  return chain;
}

}  // namespace baxter_pivoting
