// Forward kinematics, geometric Jacobian and a limit-respecting damped least-squares velocity map for
// one serial chain of a URDF (Baxter's arm: base -> <side>_gripper). ROS-free: the URDF text is
// parsed with urdfdom and turned into a plain Eigen chain, so the same numbers come out of whatever
// `/robot_description` holds (the simulator's URDF or the real robot's calibrated one).
//
// Shared by the simulated Baxter (endpoint state, pivot-point accelerations) and the executor
// (gripper twist -> joint velocities).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace baxter_pivoting {

/// Position (rad or m) and speed (rad/s or m/s) limits of one joint. Continuous joints have
/// infinite position limits; a velocity of 0 in the URDF means "no limit" and is stored as infinity.
struct JointLimits {
  double lower, upper, velocity;
};

/// Mass, centre of mass and rotational inertia of a rigid body, all in one frame (a URDF
/// <inertial>). Used for the joint torques, inertia and gravity torques (arm_dynamics.h).
struct RigidBodyInertia {
  double mass = 0.0;                                    ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        ///< m, centre of mass in the frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    ///< kg m^2 about the com, frame axes

  /// The same body expressed in a parent frame, `parent_T_frame` being this frame in the parent.
  RigidBodyInertia transformed(const Eigen::Isometry3d& parent_T_frame) const;
  /// This body and `other` (same frame) as one rigid body (parallel-axis theorem).
  RigidBodyInertia combined(const RigidBodyInertia& other) const;
  /// Inertia about the line through `point` along the unit vector `axis` (both in the frame).
  double inertiaAbout(const Eigen::Vector3d& point, const Eigen::Vector3d& axis) const;
};

class ArmKinematics {
 public:
  /// Chain from base_link to tip_link of a URDF XML string; throws std::invalid_argument on error
  /// (unparsable XML, unknown links, tip not below base, unsupported joint types in the chain).
  static ArmKinematics fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                const std::string& tip_link);

  /// The movable joints in chain order, e.g. left_s0 ... left_w2.
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<JointLimits>& limits() const { return limits_; }
  int dof() const { return static_cast<int>(joint_names_.size()); }

  /// base -> tip. Throws std::invalid_argument when q has the wrong size or is not finite.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;

  /// Geometric Jacobian [v; w] of the tip origin, both expressed in the base frame.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q) const;

  /// The same for a point rigidly attached to the tip at `tip_T_point` (e.g. the pivot frame):
  /// the linear rows are the velocity of that point, the angular rows are unchanged.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobianAt(const Eigen::VectorXd& q,
                                                      const Eigen::Isometry3d& tip_T_point) const;

  /// Damped least squares: joint velocities for a desired tip twist [v; w] (base frame), scaled
  /// down uniformly so that no velocity limit is exceeded and no joint would cross a position
  /// limit within `horizon` seconds. Returns the achieved fraction of the twist in *scale (may be
  /// nullptr). Throws std::invalid_argument on bad sizes, non-finite input, damping < 0 or horizon < 0.
  Eigen::VectorXd twistToJointVelocities(const Eigen::VectorXd& q, const Eigen::Matrix<double, 6, 1>& twist,
                                         double damping, double horizon, double* scale) const;

  /// Each joint's velocity limit (1 for a joint without one): weights that share a motion among the
  /// joints by how fast each may go (velocity_envelope.h, law kEq7).
  Eigen::VectorXd velocityLimitWeights() const;

  /// Clamps q into the position limits (helper for integrators).
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;

  // ---- Inertial data (for arm_dynamics.h and joint_acceleration_limits.h; the kinematics above do not use it) ---

  /// Effort limit of each joint (N m or N) from the URDF's <limit effort>; infinity when absent or 0.
  const std::vector<double>& efforts() const { return efforts_; }
  /// The rigid body each joint moves, expressed in that joint's moving frame (movingFrames()): the
  /// joint's child link and every link fixed to it up to the next movable joint of the chain, plus
  /// every link hanging off it outside the chain (e.g. the fingers below the tip), taken rigid at
  /// their zero joint positions. Links without an <inertial> contribute nothing.
  const std::vector<RigidBodyInertia>& segmentInertias() const { return segment_inertias_; }
  /// base -> the frame of each movable joint after its motion (the child link's frame before any
  /// fixed joint); the joint's axis in it is jointAxis(i). Throws like forward().
  std::vector<Eigen::Isometry3d> movingFrames(const Eigen::VectorXd& q) const;
  /// The joint's unit axis in its own frame (the same before and after its motion).
  Eigen::Vector3d jointAxis(int i) const { return segments_.at(static_cast<std::size_t>(i)).axis; }
  bool isPrismatic(int i) const { return segments_.at(static_cast<std::size_t>(i)).prismatic; }
  /// The tip in the last joint's moving frame.
  const Eigen::Isometry3d& tipOffset() const { return tip_offset_; }

 private:
  /// One movable joint: the fixed transform from the previous joint's moving frame to this joint's
  /// frame (all fixed joints in between folded in), then motion along/about `axis`.
  struct Segment {
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
    bool prismatic;
  };
  void checkJointVector(const Eigen::VectorXd& q, const char* what) const;
  /// Frames of every joint (after its origin, before its motion) and the tip, in base.
  void jointFrames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* frames, Eigen::Isometry3d* tip) const;

  std::vector<Segment> segments_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();  ///< last movable joint -> tip
  std::vector<std::string> joint_names_;
  std::vector<JointLimits> limits_;
  std::vector<double> efforts_;
  std::vector<RigidBodyInertia> segment_inertias_;
};

}  // namespace baxter_pivoting
