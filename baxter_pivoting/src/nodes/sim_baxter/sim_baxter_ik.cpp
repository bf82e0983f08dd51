// The simulated Baxter's IK service (see sim_baxter_ik.h).
#include "sim_baxter_ik.h"

#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>
#include <utility>

#include "baxter_pivoting/kinematics/position_ik.h"

namespace baxter_pivoting {

namespace {

// s: a lookup may wait this long for a transform it does not have yet, so that a pose in a frame
// that never appears cannot hold the service (and the caller) for long.
constexpr double kLookupTimeout = 0.1;

// A JointState seed read for one limb.
enum class SeedRead {
  kNone,     ///< empty: no user seed (the .srv: empty arrays leave the user seed unused)
  kUsable,   ///< all of the limb's joints, finite
  kPartial,  ///< valid names, but not all of the limb's joints: no user seed
  kBad,      ///< names/positions of different lengths, an unknown or repeated name, a non-finite angle
};

SeedRead readSeed(const sensor_msgs::JointState& seed, const std::vector<std::string>& limb_joints,
                  const std::vector<std::string>& known_joints, Eigen::VectorXd* q, std::string* problem) {
  if (seed.name.empty() && seed.position.empty()) return SeedRead::kNone;
  if (seed.name.size() != seed.position.size()) {
    *problem = "the seed has " + std::to_string(seed.name.size()) + " names and " +
               std::to_string(seed.position.size()) + " positions";
    return SeedRead::kBad;
  }
  std::set<std::string> seen;
  *q = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(limb_joints.size()), std::nan(""));
  for (std::size_t i = 0; i < seed.name.size(); ++i) {
    const std::string& name = seed.name[i];
    const bool known = std::find(known_joints.begin(), known_joints.end(), name) != known_joints.end();
    if (!known || !seen.insert(name).second) {
      *problem = "the seed names joint '" + name + "' " + (known ? "twice" : "that the arms do not have");
      return SeedRead::kBad;
    }
    const auto it = std::find(limb_joints.begin(), limb_joints.end(), name);
    if (it == limb_joints.end()) continue;  // the other limb's: ignored
    if (!std::isfinite(seed.position[i])) {
      *problem = "the seed's " + name + " is not finite";
      return SeedRead::kBad;
    }
    (*q)[it - limb_joints.begin()] = seed.position[i];
  }
  return q->allFinite() ? SeedRead::kUsable : SeedRead::kPartial;
}

}  // namespace

SimBaxterIk::SimBaxterIk(ros::NodeHandle& nh, const std::string& base_frame, std::vector<Limb> limbs,
                         CurrentJoints current)
    : base_frame_(base_frame),
      limbs_(std::move(limbs)),
      current_(std::move(current)),
      tf_listener_(tf_buffer_, nh),
      nh_(nh),
      spinner_(1, &queue_) {
  nh_.setCallbackQueue(&queue_);
  for (const Limb& limb : limbs_)
    for (const std::string& name : limb.kinematics.jointNames()) known_joints_.push_back(name);
  for (std::size_t k = 0; k < limbs_.size(); ++k)
    services_.push_back(nh_.advertiseService<SolvePositionIK::Request, SolvePositionIK::Response>(
        "/ExternalTools/" + limbs_[k].side + "/PositionKinematicsNode/IKService",
        [this, k](SolvePositionIK::Request& req, SolvePositionIK::Response& res) { return onSolve(k, req, res); }));
  spinner_.start();
}

bool SimBaxterIk::targetInBase(const geometry_msgs::PoseStamped& pose, Eigen::Isometry3d* base_T_tip,
                               std::string* problem) {
  const geometry_msgs::Point& p = pose.pose.position;
  const geometry_msgs::Quaternion& o = pose.pose.orientation;
  const Eigen::Vector3d position(p.x, p.y, p.z);
  Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  if (!position.allFinite() || !q.coeffs().allFinite()) {
    *problem = "the pose is not finite";
    return false;
  }
  // Normalised like any tf client would; only a (near) zero quaternion has no orientation.
  if (!(q.norm() > 1e-6)) {
    *problem = "the orientation is a zero quaternion";
    return false;
  }
  q.normalize();
  Eigen::Isometry3d frame_T_tip = Eigen::Isometry3d::Identity();
  frame_T_tip.translation() = position;
  frame_T_tip.linear() = q.toRotationMatrix();
  std::string frame = pose.header.frame_id;
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);  // tf1-style names
  if (frame.empty() || frame == base_frame_) {
    *base_T_tip = frame_T_tip;
    return true;
  }
  try {
    // The frame as it is now: the service solves for where the arm should go, not where it was.
    *base_T_tip = tf2::transformToEigen(
                      tf_buffer_.lookupTransform(base_frame_, frame, ros::Time(0), ros::Duration(kLookupTimeout))) *
                  frame_T_tip;
  } catch (const tf2::TransformException& e) {
    *problem = "no transform " + base_frame_ + " -> " + frame + ": " + e.what();
    return false;
  }
  return true;
}

bool SimBaxterIk::onSolve(std::size_t k, SolvePositionIK::Request& req, SolvePositionIK::Response& res) {
  const Limb& limb = limbs_[k];
  const std::vector<std::string>& names = limb.kinematics.jointNames();
  const std::size_t n = req.pose_stamp.size();
  res.joints.assign(n, sensor_msgs::JointState());
  res.isValid.assign(n, false);
  res.result_type.assign(n, SolvePositionIK::Response::RESULT_INVALID);
  Eigen::VectorXd current;
  try {
    current = current_(k);
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(1.0, "sim_baxter IK: no current joints (%s): SEED_CURRENT fails", e.what());
  }
  const IkSeed mode = static_cast<IkSeed>(req.seed_mode);
  const bool uses_user_seed = mode == IkSeed::kAuto || mode == IkSeed::kUser;
  const ros::Time stamp = ros::Time::now();
  for (std::size_t i = 0; i < n; ++i) {
    // An invalid answer still names the limb's joints, with no positions: a client that zips
    // name[] and position[] without looking at isValid gets nothing to move to (the robot's own
    // simulator leaves position[] empty too).
    sensor_msgs::JointState& joints = res.joints[i];
    joints.header.stamp = stamp;
    joints.name = names;
    std::string problem;
    try {
      Eigen::Isometry3d target;
      if (!targetInBase(req.pose_stamp[i], &target, &problem)) {
        ROS_WARN_THROTTLE(1.0, "sim_baxter IK (%s) pose %zu invalid: %s", limb.side.c_str(), i, problem.c_str());
        continue;
      }
      Eigen::VectorXd seed;
      const SeedRead read = uses_user_seed && i < req.seed_angles.size()
                                ? readSeed(req.seed_angles[i], names, known_joints_, &seed, &problem)
                                : SeedRead::kNone;
      if (read == SeedRead::kBad) {
        ROS_WARN_THROTTLE(1.0, "sim_baxter IK (%s) pose %zu invalid: %s", limb.side.c_str(), i, problem.c_str());
        continue;
      }
      const PositionIkAnswer answer = solvePositionIk(limb.kinematics, target, mode,
                                                      read == SeedRead::kUsable ? &seed : nullptr, current);
      if (!answer.valid) continue;
      joints.position.assign(answer.q.data(), answer.q.data() + answer.q.size());
      res.isValid[i] = true;
      res.result_type[i] = static_cast<std::uint8_t>(answer.result_type);
    } catch (const std::exception& e) {
      // Never take the node down for one request: that pose is invalid.
      ROS_ERROR_THROTTLE(1.0, "sim_baxter IK (%s) pose %zu: %s", limb.side.c_str(), i, e.what());
      joints.position.clear();
      res.isValid[i] = false;
      res.result_type[i] = SolvePositionIK::Response::RESULT_INVALID;
    }
  }
  return true;
}

}  // namespace baxter_pivoting
