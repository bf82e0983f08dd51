#include "baxter_pivoting/execution/pivot_stages.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/util/format.h"
#include "session_text.h"

namespace baxter_pivoting {

using session_text::formatted;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PivotMotionShares jointMotionShares(const ArmKinematics& kinematics, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const Eigen::Isometry3d& tip_T_pivot, double angle,
                                    double coupling_length) {
  const Twist pivot_twist = kinematics.jacobianAt(q, tip_T_pivot) * qd;
  const Eigen::Matrix3d base_R_pivot = (kinematics.forward(q) * tip_T_pivot).linear();
  return pivotMotionShares(base_R_pivot, pivot_twist, angle, coupling_length);
}

// ---- Stage1Controller -------------------------------------------------------------------------------
Stage1Controller::Stage1Controller(const ArmKinematics& kinematics, Stage1Setup setup, double angle, double theta_dot0,
                                   const Stage1Profile& profile, double release_at, double allowance,
                                   double command_timeout, std::optional<JointMove> carried, double blend)
    : kinematics_(kinematics),
      setup_(std::move(setup)),
      angle_(angle),
      theta_dot0_(theta_dot0),
      profile_(profile),
      // The profile's own clock, for a loop that runs late (stage1_timing.h). Blended into a reach,
      // the approach still runs for `blend`, its velocity added to stage 1's; there the clock only
      // stretches (the approach's own deceleration is in the same command).
      timing_(profile, release_at, allowance, command_timeout, carried ? blend : 0.0),
      carried_(std::move(carried)),
      blend_(carried_ ? blend : 0.0),
      carried_from_(carried_ ? carried_->duration() - blend_ : 0.0) {}

Stage1Controller::Command Stage1Controller::step(double t, const Eigen::VectorXd& q) {
  Command c;
  const Stage1Timing::Cycle cycle = timing_.advance(t);
  c.release = cycle.release;
  c.stop = cycle.stop;
  c.ramp_scale = cycle.scale;
  if (c.stop) return c;
  c.qdot = stage1JointVelocities(kinematics_, q, setup_, angle_, theta_dot0_, cycle.scale, &c.twist_scale);
  if (timing_.clock() >= profile_.ramp_time) full_speed_scale_ = std::min(full_speed_scale_, c.twist_scale);
  const double clock = timing_.clock();
  if (carried_ && clock < blend_) {
    const std::vector<double> v = carried_->velocityAt(carried_from_ + clock);
    c.qdot += Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  return c;
}

// ---- PivotStages -----------------------------------------------------------------------------------
PivotStages::PivotStages(ArmMotions& motions, const ArmKinematics& kinematics, const VelocityEnvelope& envelope,
                         Stage1Setup setup, PivotStagesSettings settings)
    : motions_(motions),
      port_(motions.port()),
      kinematics_(kinematics),
      envelope_(envelope),
      setup_(std::move(setup)),
      settings_(settings) {}

void PivotStages::useRadius(double radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) throw std::invalid_argument("the grasp's r must be > 0");
  setup_.tool_radius = radius;
  settings_.coupling_length = setup_.couplingLength();
}

double PivotStages::releaseAt(double finger_distance) {
  return releaseCommandTime(motions_.settings().gripper_timing, port_.fingerDistance(), finger_distance,
                            settings_.release_sync_offset);
}

double PivotStages::cruiseTime(double release_at) const {
  // The fingers must not loosen while the arm still accelerates, or the tool would lag behind:
  // they start to move a latency after the release command, so the command may go out that much
  // before the cruise begins (one command period to spare). Counting the latency too would stretch
  // the cruise past what the envelope tabulates, and plans at the table's edge would then travel
  // past stage 1's room.
  return std::max(setup_.stage1.cruise_time,
                  -release_at - motions_.settings().gripper_timing.latency + 1.0 / settings_.command_rate);
}

Stage1Setup PivotStages::setupFrom(const Eigen::VectorXd& start_pose, const Eigen::Isometry3d& tip_T_pivot,
                                   double finger_distance) {
  Stage1Setup setup = setup_;
  setup.start_pose = start_pose;
  setup.tip_T_pivot = tip_T_pivot;
  setup.stage1.cruise_time = cruiseTime(releaseAt(finger_distance));
  return setup;
}

PivotStages::Motion PivotStages::prepare(double angle, const PlanAnswer& action, const Eigen::Isometry3d& tip_T_pivot,
                                         const ReachPlan* reach) {
  Motion m;
  m.angle = angle;
  m.initial_velocity = action.initial_velocity;
  // Relative to the stop command; negative: before it (the fingers open while the arm cruises).
  m.release_at = releaseAt(action.finger_distance);
  m.tip_T_pivot = tip_T_pivot;
  m.release_percent = motions_.settings().gripper.percentFromDistance(action.finger_distance);
  if (reach) {
    // The reach's final segment as planned from its via point (the arm is not there yet): the same
    // law, the same cruise (the fingers' timing), checked by planReach.
    m.profile = reach->final_segment;
    m.arm_stop_duration = reach->stop_time;
    return m;
  }
  // The motion the planner's envelope was computed for, from where the arm is now, with the
  // cruise the fingers need: the check gives the ramp and the stop time, or names what binds.
  Stage1Setup setup = setup_;
  setup.start_pose = port_.joints().position;
  setup.tip_T_pivot = tip_T_pivot;
  setup.stage1.cruise_time = cruiseTime(m.release_at);
  Stage1Check c;
  try {
    c = checkStage1(kinematics_, setup, angle, m.initial_velocity);
  } catch (const std::invalid_argument& e) {
    throw SessionAborted{std::string("stage 1 cannot be checked: ") + e.what()};
  }
  if (!c.feasible)
    throw SessionAborted{"theta_dot_0 = " + formatShort(m.initial_velocity) + " rad/s at " + formatShort(angle) +
                         " rad is not deliverable from the current pose: " + describe(c, kinematics_)};
  m.profile.ramp_time = c.ramp_time;
  m.profile.cruise_time = setup.stage1.cruise_time;
  m.arm_stop_duration = c.stop_time;
  return m;
}

ExecutedPivot PivotStages::execute(const Motion& motion, const PlanAnswer& action, const ReachPlan* reach) {
  if (envelope_.empty()) throw SessionAborted{"no velocity envelope: stage 1 is driven by its law"};
  const Stage1Outcome accelerated = stage1(motion, reach);
  const Stage2Outcome stopped = stage2(motion, accelerated.released);
  stage3(action, stopped, motion.arm_stop_duration);
  ExecutedPivot out;
  if (reach) out.reach_target = reach->target;
  const DeliveredVelocity delivered =
      deliveredInitialVelocity(accelerated.measured(), action.initial_velocity, accelerated.twist_scale);
  out.initial_velocity = delivered.value;
  if (!delivered.measured)
    port_.note(LogLevel::kWarn, formatted("no usable joint velocities from the cruise (%.3f rad/s); the observation "
                                        "uses the commanded %.3f rad/s", accelerated.measured(), delivered.commanded));
  out.stop = observedStop(motion, accelerated, stopped, delivered);
  // Where the camera on the gripper saw the tool before the fingers opened: stage 1's slip.
  const CruiseWindow& w = accelerated.cruise;
  out.stop.release_angle = std::isnan(w.from) || w.fingers_from < w.from ? kNaN
                                                                         : port_.cruiseAngle(w.from, w.fingers_from, w.stop_at);
  return out;
}

StopProfile PivotStages::observedStop(const Motion& m, const Stage1Outcome& accelerated, const Stage2Outcome& stopped,
                                      const DeliveredVelocity& delivered) const {
  // The stop as the planner predicted it (the envelope's deceleration and split at this angle).
  const StopProfile expected = stopFor(envelope_, settings_.stop_from_envelope,
                                       StopProfile::finite(settings_.stop_deceleration), m.angle, m.initial_velocity);
  StopProfile stop = expected;
  if (delivered.measured) {
    port_.note(LogLevel::kInfo, formatted("theta_dot_0 delivered %.3f rad/s (commanded %.3f)", delivered.value,
                                        delivered.commanded));
    // The stop's push depends on how theta_dot_0 was made (dynamics/release_model.h StopProfile):
    // the gripper's turn and the pivot point's motion along the tool, measured here with it.
    const PivotMotionShares& s = *accelerated.shares;  // measured: the shares exist
    if (delivered.value != 0.0) {
      const double turn = s.turn / delivered.value, along = s.along / delivered.value;
      port_.note(LogLevel::kInfo,
                 formatted("of theta_dot_0, %.2f across the tool and %.2f from the gripper's turn; the pivot point also "
                         "moved along the tool at %.2f of it (the plan's split: turn %.2f, along %.2f)",
                         s.across / delivered.value, turn, along, expected.turn_share, expected.along_share));
      if (settings_.stop_split && std::abs(turn) <= kMaxStopShare && std::abs(along) <= kMaxStopShare) {
        stop.turn_share = turn;
        stop.along_share = along;
      }
    }
  }
  // Stage 1's ramp as driven, in the closed grip: what the estimator needs to tell a slip in the
  // closed grip from friction.
  const ArmMotionSettings& arm = motions_.settings();
  if (m.profile.ramp_time > 0.0)
    stop = stop.withRamp(std::abs(delivered.value) / m.profile.ramp_time, arm.gripper.distanceFromPercent(arm.grip_percent));
  // The stop as the joints did it (the release model the estimator fits with).
  const double measured = measuredStopDeceleration(stopped.samples, delivered.value);
  const double resolution = stopResolution(stopped.samples);
  stop.deceleration = reportedStopDeceleration(measured, expected.deceleration, delivered.value, resolution);
  port_.note(LogLevel::kInfo, formatted("stop deceleration %.0f rad/s^2 (measured %.0f from %zu joint states %.1f ms "
                                      "apart, expected %.0f)", stop.deceleration, measured, stopped.samples.size(),
                                      resolution * 1e3, expected.deceleration));
  return stop;
}

PivotStages::Stage1Outcome PivotStages::stage1(const Motion& m, const ReachPlan* reach) {
  // Stage 1: ramp up to the planned velocity and cruise; the fingers start opening during the
  // cruise when they need longer than the stop to reach d*.
  port_.enterStage(PivotStage::kAccelerating);
  const double period = 1.0 / settings_.command_rate;
  const double allowance = std::max(1.5 * period, settings_.late_step);
  const double blend = reach ? reach->blend_time : 0.0;
  Stage1Setup setup = setup_;
  setup.tip_T_pivot = m.tip_T_pivot;
  Stage1Controller controller(kinematics_, setup, m.angle, m.initial_velocity, m.profile, m.release_at, allowance,
                              settings_.command_timeout,
                              blend > 0.0 ? std::optional<JointMove>(reachApproach(*reach)) : std::nullopt, blend);
  const double latency = motions_.settings().gripper_timing.latency;
  const double start = port_.clock();
  CommandCycle cycle(port_, period);
  Stage1Outcome out;
  while (true) {
    port_.check();
    const double now = port_.clock();
    const Stage1Controller::Command c = controller.step(now - start, port_.joints().position);
    if (c.release) {
      port_.gripperGo(m.release_percent);
      out.released = true;
      out.cruise.fingers_from = now + latency;
    }
    if (c.stop) {
      out.cruise.stop_at = now;
      if (!out.released || out.cruise.fingers_from > out.cruise.stop_at) out.cruise.fingers_from = out.cruise.stop_at;
      break;
    }
    if (c.ramp_scale > 0.0 && c.twist_scale < settings_.min_twist_scale)
      throw SessionAborted{"the joint limits bind in stage 1: only " + formatNumber(100.0 * c.twist_scale) +
                           " % of theta_dot_0 = " + formatShort(m.initial_velocity) +
                           " rad/s is deliverable from the start pose (lower the planner's velocity limit or choose "
                           "a start pose with more room)"};
    port_.commandVelocities(c.qdot);
    cycle.sleep();
  }
  out.twist_scale = controller.fullSpeedTwistScale();
  const Stage1Timing& timing = controller.timing();
  if (timing.lateCycles() > 0)
    port_.note(LogLevel::kInfo, formatted("stage 1 ran late: %d command cycles more than %.1f ms apart (the longest "
                                        "%.1f ms); travel %.4f s at full speed, planned %.4f", timing.lateCycles(),
                                        1e3 * allowance, 1e3 * timing.largestGap(), timing.travel(),
                                        timing.plannedTravel()));
  // What the stop hands the tool, from the joints' own velocities at full speed.
  if (!std::isnan(timing.cruiseStart())) {
    out.cruise.from = start + timing.cruiseStart();
    const JointReading joints = port_.joints();
    if (joints.stamp >= out.cruise.from && joints.velocity.allFinite())
      out.shares = jointMotionShares(kinematics_, joints.position, joints.velocity, m.tip_T_pivot, m.angle,
                                     settings_.coupling_length);
  }
  return out;
}

PivotStages::Stage2Outcome PivotStages::stage2(const Motion& m, bool released) {
  // Stage 2: stop as abruptly as the arm allows; the fingers reach d* at the sync point.
  port_.enterStage(PivotStage::kReleasing);
  Stage2Outcome out;
  out.stop = port_.clock();
  CommandCycle cycle(port_, 1.0 / settings_.command_rate);
  const double zero_until = std::max(settings_.stop_hold_time, m.release_at);
  double last_stamp = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd zero;
  while (true) {
    port_.check();
    const double t = port_.clock() - out.stop;
    const JointReading joints = port_.joints();
    if (zero.size() == 0) zero = Eigen::VectorXd::Zero(joints.position.size());
    if (joints.stamp > last_stamp && joints.velocity.allFinite()) {
      last_stamp = joints.stamp;
      const PivotMotionShares s = jointMotionShares(kinematics_, joints.position, joints.velocity, m.tip_T_pivot,
                                                    m.angle, settings_.coupling_length);
      out.samples.push_back({joints.stamp - out.stop, s.across + s.turn});
    }
    if (!released && t >= m.release_at) {
      port_.gripperGo(m.release_percent);
      released = true;
    }
    if (t >= zero_until) break;
    port_.commandVelocities(zero);
    cycle.sleep();
  }
  out.hold = port_.joints().position;
  port_.commandPositions(out.hold);
  return out;
}

void PivotStages::stage3(const PlanAnswer& action, const Stage2Outcome& stopped, double arm_stop_duration) {
  // Stage 3: the tool turns freely. Where gravity would pull it back once it stops, close the
  // fingers at the predicted stop time (paper Sec. IV-A.3).
  port_.enterStage(PivotStage::kRotating);
  const ArmMotionSettings& arm = motions_.settings();
  const double grip_distance = arm.gripper.distanceFromPercent(arm.grip_percent);
  const double stop_time = std::max(0.0, action.predicted_stop_time);
  if (!action.held_at_stop) {
    const double regrip_at = regripCommandTime(arm.gripper_timing, action.finger_distance, grip_distance,
                                               arm_stop_duration, stop_time);
    const double wait = regrip_at - (port_.clock() - stopped.stop);
    if (wait > 0.0) motions_.holdFor(stopped.hold, wait);
    port_.gripperGo(arm.grip_percent);
  }
  const double settle = arm_stop_duration + stop_time + settings_.settle - (port_.clock() - stopped.stop);
  if (settle > 0.0) motions_.holdFor(stopped.hold, settle);
}

}  // namespace baxter_pivoting
