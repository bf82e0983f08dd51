// Stages 1-3 of one pivot (paper Sec. IV-A), without ROS, on an ArmPort:
//  1. the stage-1 controller (Stage1Controller::step): the tool gripped, the arm drives the pivot
//     point by the velocity envelope's law (kinematics/stage1_law.h) through a cosine ramp and a
//     cruise until an instantaneous stop would hand the tool theta_dot_0 (Eq. 7); the fingers'
//     release command goes out during the cruise when they need longer than the stop to reach d*;
//     with a combined reach, the approach's velocity is added while the two overlap;
//  2. the stop, as abrupt as the joints allow, timed so that the fingers reach d* at its start;
//  3. the free turn, with the re-grip at the predicted stop where gravity would pull the tool back.
// What the observation needs comes back in ExecutedPivot: the theta_dot_0 the joints delivered,
// the stop's deceleration and split as measured, the cruise's angle.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/execution/arm_motions.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/session_types.h"
#include "baxter_pivoting/execution/stage1_timing.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {

/// The split of theta_dot_0 that the joint velocities `qd` at `q` give the tool at `angle` (Eq. 7:
/// across + turn; pivotMotionShares at the lever `coupling_length`).
PivotMotionShares jointMotionShares(const ArmKinematics& kinematics, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const Eigen::Isometry3d& tip_T_pivot, double angle,
                                    double coupling_length);

/// Stage 1's one law path: each command cycle, the joint velocities for the profile's share of
/// theta_dot_0 at the joints where the arm is (stage1JointVelocities), the fingers' release and
/// the stop from Stage1Timing, and a blended reach's approach velocity added until it ends.
class Stage1Controller {
 public:
  struct Command {
    Eigen::VectorXd qdot;  ///< rad/s to command now (empty when `stop`)
    bool release = false;  ///< send the fingers' release command now (once)
    bool stop = false;     ///< stage 1 is over: stop now
    double twist_scale = 1.0;  ///< of the law's velocity the joint limits allow this cycle
    double ramp_scale = 0.0;   ///< of the full velocity the profile asks for this cycle
  };
  /// `setup` with the pivot frame and the cruise of this pivot; `release_at` s relative to the stop
  /// (Stage1Timing); `allowance` the clock step a late cycle may take; `command_timeout` how long the
  /// arm keeps moving on one command; `carried`: a reach's approach, of which the last `blend` s
  /// overlap the ramp. Throws std::invalid_argument on bad timing.
  Stage1Controller(const ArmKinematics& kinematics, Stage1Setup setup, double angle, double theta_dot0,
                   const Stage1Profile& profile, double release_at, double allowance, double command_timeout,
                   std::optional<JointMove> carried = std::nullopt, double blend = 0.0);
  /// The command at `t` s since stage 1 started, with the arm at `q`.
  Command step(double t, const Eigen::VectorXd& q);
  const Stage1Timing& timing() const { return timing_; }
  /// The smallest twist_scale at full speed so far (1 before the cruise).
  double fullSpeedTwistScale() const { return full_speed_scale_; }

 private:
  const ArmKinematics& kinematics_;
  Stage1Setup setup_;
  double angle_, theta_dot0_;
  Stage1Profile profile_;
  Stage1Timing timing_;
  std::optional<JointMove> carried_;
  double blend_, carried_from_;
  double full_speed_scale_ = 1.0;
};

struct PivotStagesSettings {
  double command_rate = 800.0;  ///< Hz of stage 1-2's velocity commands
  double late_step = 0.004;     ///< s, stage1/late_step
  double command_timeout = 0.2; ///< s the robot keeps moving on a velocity command (Baxter's default)
  double min_twist_scale = 0.85;  ///< kinematics/min_twist_scale: below it the joint limits bind, abort
  double release_sync_offset = 0.0;  ///< s after the stop command at which the fingers reach d*
  double stop_hold_time = 0.2;  ///< s of zero velocities before the position hold
  double settle = 0.2;          ///< s after the predicted stop before the pivot counts as done (timeouts/settle)
  double coupling_length = 0.084;  ///< m, the release model's lever L
  /// The stop the observation reports when the joints cannot measure it (release/stop_deceleration,
  /// release/stop envelope), and whether the measured split of theta_dot_0 goes with it.
  double stop_deceleration = std::numeric_limits<double>::infinity();
  bool stop_from_envelope = true;
  bool stop_split = true;
};

class PivotStages {
 public:
  /// One pivot's motion, fixed before stage 1 starts.
  struct Motion {
    double angle = 0.0;             ///< rad, the tool's at the start
    double initial_velocity = 0.0;  ///< rad/s, the plan's theta_dot_0 (sign = direction)
    Stage1Profile profile;
    double release_at = 0.0;        ///< s relative to the stop command
    double release_percent = 0.0;
    Eigen::Isometry3d tip_T_pivot = Eigen::Isometry3d::Identity();
    double arm_stop_duration = 0.0;  ///< s the stop takes (stage 1's check, or the reach's plan)
  };

  /// `setup`: the envelope's stage-1 set-up for the start pose (ros/envelope_params.h), whose
  /// cruise the planner's table assumed; `envelope` the planner's table (the stop the plan
  /// predicted), which must outlive this and hold the table before the first execute (empty:
  /// execute throws SessionAborted).
  PivotStages(ArmMotions& motions, const ArmKinematics& kinematics, const VelocityEnvelope& envelope,
              Stage1Setup setup, PivotStagesSettings settings);

  /// Stage 1's motion from where the arm is (checkStage1: the ramp and the stop time, or
  /// SessionAborted naming what binds); with `reach`, the reach's final segment as planned from its
  /// via point.
  Motion prepare(double angle, const PlanAnswer& action, const Eigen::Isometry3d& tip_T_pivot,
                 const ReachPlan* reach = nullptr);
  /// Stages 1-3 of `motion`; with `reach`, stage 1 blended into the end of its approach.
  ExecutedPivot execute(const Motion& motion, const PlanAnswer& action, const ReachPlan* reach = nullptr);

  /// When the stage-2 gripper command goes out (s from the stop command) to open the fingers from
  /// where they are to `finger_distance`.
  double releaseAt(double finger_distance);
  /// The stage-1 cruise: the configured one, longer when the fingers need it to open in time.
  double cruiseTime(double release_at) const;
  /// A measured grasp: stage 1's lever (the law's and the observation's split) for the grasp's r.
  /// The envelope given at construction is the caller's to update for it.
  void useRadius(double radius);

  /// The stage-1 set-up from `start_pose` with the pivot frame and the cruise for `finger_distance`
  /// (what a reach plans its final segment with).
  Stage1Setup setupFrom(const Eigen::VectorXd& start_pose, const Eigen::Isometry3d& tip_T_pivot,
                        double finger_distance);

 private:
  /// Stage 1's cruise in the closed grip, where the camera sees its slip: from the cruise's start
  /// to the fingers' first motion (the release command plus the gripper's latency, or the stop
  /// command), and the stop command (s on the port's clock; `from` NaN: no cruise was timed).
  struct CruiseWindow {
    double from = std::numeric_limits<double>::quiet_NaN(), fingers_from = 0.0, stop_at = 0.0;
  };
  struct Stage1Outcome {
    bool released = false;
    double twist_scale = 1.0;
    std::optional<PivotMotionShares> shares;  ///< the last joint state of the cruise, split
    double measured() const { return shares ? shares->across + shares->turn : std::numeric_limits<double>::quiet_NaN(); }
    CruiseWindow cruise;
  };
  struct Stage2Outcome {
    double stop = 0.0;  ///< when the stop command went out
    Eigen::VectorXd hold;
    std::vector<StopSample> samples;
  };
  Stage1Outcome stage1(const Motion& m, const ReachPlan* reach);
  Stage2Outcome stage2(const Motion& m, bool released);
  void stage3(const PlanAnswer& action, const Stage2Outcome& stopped, double arm_stop_duration);
  /// The observation's stop: the plan's, with the measured split, the ramp and the measured deceleration.
  StopProfile observedStop(const Motion& m, const Stage1Outcome& accelerated, const Stage2Outcome& stopped,
                           const DeliveredVelocity& delivered) const;

  ArmMotions& motions_;
  ArmPort& port_;
  const ArmKinematics& kinematics_;
  const VelocityEnvelope& envelope_;
  Stage1Setup setup_;
  PivotStagesSettings settings_;
};

}  // namespace baxter_pivoting
