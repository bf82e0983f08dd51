// Test and bench support: the pivot session's world without ROS (test_pivot_session_sim.cpp, bench_estimator): the core
// SimWorld (Baxter's left arm from the package's URDF, its electric gripper, the tool with the
// world's own friction) stepped at 1 kHz on a simulated clock, behind both of the session's ports.
// Stages 1-3 and the joint moves are the core's (PivotStages, ArmMotions, as the executor node runs
// them); the planner is the core PivotPlanner, the estimator the core FrictionEstimator, the camera
// the tool's true angle plus the tag's noise once the tool is still. Only the message passing of the
// ROS graph is missing. The settings are config/*.yaml's defaults, written out here.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/execution/arm_motions.h"
#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/execution/pivot_stages.h"
#include "baxter_pivoting/execution/plane_gravity.h"
#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/planner/grasp_planners.h"
#include "baxter_pivoting/tag/grasp_offset.h"
#include "baxter_pivoting/sim/sim_world.h"
#include "baxter_pivoting/testing/baxter_arm.h"

namespace baxter_pivoting {
namespace sim_session {

/// What differs between runs: the world's truth and the belief the stack starts from.
struct WorldSpec {
  double true_mu = 0.00568, true_xi = 11.976;  ///< the world's friction (config/sim.yaml)
  double guess_mu = 0.1, guess_xi = 1.0;       ///< the paper's wrong initial guess (Fig. 9)
  double finger_sigma = 0.0001;                ///< m, the world's finger repeatability
  double velocity_error_sigma = 0.02;          ///< the world's arm velocity error
  double tag_sigma = 0.003;                    ///< rad, a still tool's measured angle
  unsigned seed = 1;
  // The grasp: the world's (0: the belief's, config/tool.yaml) and how the stack measures it.
  double world_radius = 0.0;     ///< m, r in the world
  double belief_radius = 0.0;    ///< m, r in the nodes' configuration (0: the paper's 0.084)
  double world_d0 = 0.0;         ///< m, the tool's thickness at the grasp in the world
  double finger_offset = 0.0;    ///< m, the world's systematic finger error
  bool measure_grasp = true;     ///< executor grasp/measure
  bool coulomb_bound = false;    ///< planner coulomb_bound (the MuJoCo world's Fig. 9 turns it on)
  double tag_place_sigma = 0.0003;  ///< m, one still window's tag place, per frame (the camera's noise)
  double calibration_sigma = 0.001; ///< m, the camera's position error, drawn once per world
  GridSpec velocities{-21.0, 21.0, 0.28};  ///< rad/s, the planner's grid (config/planner_v15.yaml: 0..15 step 0.2)
};

/// The camera's grasp settings (config/camera.yaml grasp/*, tool.yaml tool/tag_offset*).
inline GraspOffsetConfig graspOffsetConfig() { return GraspOffsetConfig{}; }


inline GripperMapping robotGripper() {  // config/robot.yaml gripper/*
  GripperMapping g;
  g.closed_distance = 0.016;
  g.open_distance = 0.016 + 100.0 * 0.0004167;
  return g;
}

/// config/robot.yaml envelope/* for the paper's tool at the executor's start pose.
inline Stage1Setup envelopeSetup(const ToolParameters& tool) {
  Stage1Setup s = testing::executorEq7Stage1Setup(tool.radius, {20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0});
  s.tool_mass = tool.mass;
  s.tool_inertia = tool.inertia;
  s.coupling = InertialCoupling::kRigidBody;
  s.stage1.max_stop_time = 0.05;
  return s;
}

inline VelocityEnvelope envelopeFor(const ArmKinematics& arm, const Stage1Setup& setup) {
  std::vector<double> angles;
  for (int i = 0; i <= 35; ++i) angles.push_back(0.05 * i);
  Stage1Setup table = setup;
  table.stage1.max_distance *= 1.0 - 0.1;  // envelope/travel_margin
  VelocityEnvelope envelope = computeVelocityEnvelope(arm, table, angles, 40.0);
  envelope.scaleLimits(1.0 - 0.03);  // envelope/margin
  return envelope;
}

inline PlannerConfig plannerConfig(const VelocityEnvelope& envelope, bool coulomb_bound = false,
                                   const GridSpec& velocities = {-21.0, 21.0, 0.28}) {  // config/planner.yaml, tool.yaml release/*
  PlannerConfig c;
  c.coulomb_bound = coulomb_bound;
  c.method = "dp";
  c.mdp.states = {-0.1, 1.75, 0.05};
  c.mdp.velocities = velocities;
  c.mdp.finger_distances = {0.0171, 0.0175, 0.0179, 0.0183, 0.0187};
  c.mdp.tolerance = 0.1;
  c.mdp.integration.max_step = 0.02;
  c.mdp.integration.relative_step = 0.5;
  c.mdp.integration.max_time = 3.0;
  c.noise.velocity_sigma = 0.05;
  c.noise.finger_sigma = 0.0001;
  c.noise.samples = 5;
  c.noise.max_contact_loss = 0.01;
  c.noise.max_probe_contact_loss = 0.01;
  c.noise.keep_tool_first = true;
  c.mdp.envelope = envelope;
  // release/stop envelope with the executor's finger speed, stage 1 gripped at 0 % (16 mm)
  c.mdp.stop = StopProfile::finite(1200.0, 0.0, 0.0, 0.0833).withRamp(0.0, 0.016);
  c.mdp.stop_from_envelope = true;
  return c;
}

inline FrictionEstimatorConfig estimatorConfig(const ToolParameters& tool, double mu, double xi) {  // config/estimator.yaml
  FrictionEstimatorConfig c;
  c.tool = tool;
  c.prior_mu = mu;
  c.prior_xi = xi;
  c.prior_weight = 1.0;
  c.prior_centre = PriorCentre::kConfigured;
  c.prior_loss = LossType::kCauchy;
  c.loss = LossType::kCauchy;
  c.loss_scale = 0.05;
  c.angle_sigma = 0.005;
  c.finger_sigma = 0.0001;
  c.opening_speed = 0.0833;
  return c;
}

class SimSessionWorld : public PivotSessionPorts, public ArmPort {
 public:
  static constexpr double kDt = 0.001;          ///< s, config/sim.yaml physics_rate
  static constexpr double kJointStatePeriod = 0.01;  ///< s, /robot/joint_states at 100 Hz
  static constexpr double kCameraPeriod = 1.0 / 30.0;

  explicit SimSessionWorld(const WorldSpec& spec)
      : spec_(spec),
        rng_(spec.seed),
        tool_(beliefTool(spec)),
        kinematics_(ArmKinematics::fromUrdf(testing::baxterUrdf(), "base", "left_gripper")),
        setup_(envelopeSetup(tool_)),
        envelope_(envelopeFor(kinematics_, setup_)),
        world_(makeWorld(spec)),
        motions_(*this, motionSettings()),
        stages_(motions_, kinematics_, envelope_, setup_, stagesSettings()),
        planner_(plannerConfig(envelope_, spec.coulomb_bound, spec.velocities), tool_, FrictionParameters<double>::make(spec.guess_mu, spec.guess_xi),
                 [this](const ToolParameters& t) { return envelopeFor(kinematics_, envelopeSetup(t)); }),
        estimator_(estimatorConfig(tool_, spec.guess_mu, spec.guess_xi)),
        calibration_bias_(std::normal_distribution<double>(0.0, spec.calibration_sigma)(rng_)) {
    planner_.setRampSlip(false);
    planner_.setCoulombBound(true);  // the guess is not identified
    refreshJoints();
  }

  /// The settings the executor's session runs with (config/executor.yaml).
  PivotSessionSettings sessionSettings() const {
    PivotSessionSettings s;
    s.min_target = 0.0;
    s.vary_finger_distance = true;
    s.closest_if_unreachable = true;
    s.max_probability_loss = 0.2;
    s.max_contact_loss = 0.01;
    s.gripper = robotGripper();
    s.envelope = envelope_;
    s.reach_correct_position = 0.002;
    s.reach_correct_orientation = 0.01;
    s.reach_position_tolerance = 0.01;
    s.reach_orientation_tolerance = 0.05;
    s.grasp.radius = tool_.radius;
    s.grasp.d0 = tool_.d0;
    s.measure_grasp = spec_.measure_grasp;
    return s;
  }
  void attach(PivotSession& session) { session_ = &session; }

  double trueAngle() const { return world_.tool().theta(); }
  PivotStages& stages() { return stages_; }
  const Eigen::Isometry3d& tipTPivot() const { return world_.gripperTPivot(); }
  std::vector<std::pair<double, double>> gripperCommands;  ///< (time, percent) of every go
  const FrictionEstimator& estimator() const { return estimator_; }
  double time() const { return t_; }
  std::vector<std::pair<double, PivotStage>> stageTimes;  ///< when each of stages 1-3 was entered
  std::vector<std::string> lines;

  // ---- PivotSessionPorts ----
  double now() override { return t_; }
  void log(LogLevel, const std::string& line) override {
    lines.push_back(line);
    if (std::getenv("PIVOT_SIM_VERBOSE")) std::fprintf(stderr, "[%.3f] %s\n", t_, line.c_str());
  }
  void publish(const SessionFeedback&) override {}
  /// As the executor's start-up: the gripper's finger speed configured (gripper/configure_velocity
  /// 100), which the release timing assumes (the robot's default 50 opens the fingers at half speed).
  void prepare() override {
    GripperCommand c;
    c.id = gripper().id();
    c.command = "configure";
    c.args = "{\"velocity\": 100.0}";
    gripper().handle(c, t_);
  }
  Eigen::Isometry3d locateTarget() override { throw SessionAborted{"this world has no target poses"}; }
  AngleMeasurement measure() override {
    // The tag node's still window: the tool at rest for 0.1 s (within 2 s), then one noisy reading.
    double still = 0.0;
    for (const double until = t_ + 2.0; t_ < until && still < 0.1;) {
      advance();
      still = std::abs(world_.tool().omega()) < 0.01 ? still + kDt : 0.0;
    }
    if (still < 0.1) return {false, 0.0, "tool never still", {}};
    return {true, trueAngle() + std::normal_distribution<double>(0.0, spec_.tag_sigma)(rng_), "", radiusReading()};
  }
  /// The tag node's grasp offset: the tag's true place (r + tag_offset) seen through the camera's
  /// calibration error and eight frames' noise.
  GraspOffsetReading radiusReading() {
    const GraspOffsetConfig c = graspOffsetConfig();
    TagDistanceWindow w;
    w.count = 8;
    w.stddev = spec_.tag_place_sigma;
    w.median = worldTool().radius + c.tag_offset + calibration_bias_ +
               std::normal_distribution<double>(0.0, spec_.tag_place_sigma / std::sqrt(8.0))(rng_);
    w.depth_sensitivity = w.median / 0.35;
    return graspOffsetFromTag(w, c);
  }
  std::vector<ContactSample> takeContactSamples() override {
    std::vector<ContactSample> out;
    out.swap(rests_);
    return out;
  }
  VelocityEnvelope useGrasp(const GraspState& grasp) override {
    graspsUsed.push_back(grasp);
    // The estimator node follows /pivot/grasp: the finger error the gripper's rests show, if larger.
    const double configured = estimatorConfig(tool_, spec_.guess_mu, spec_.guess_xi).finger_sigma;
    const double finger = std::max(configured, grasp.finger_sigma);
    if (finger != estimator_.config().finger_sigma) {
      estimator_.setFingerSigma(finger);
      followEstimate();
    }
    if (grasp.radius != setup_.tool_radius) {
      setup_.tool_radius = grasp.radius;
      envelope_ = envelopeFor(kinematics_, setup_);
      stages_.useRadius(grasp.radius);
    }
    return envelope_;
  }
  std::vector<GraspState> graspsUsed;
  /// /pivot/sim/regrasp: the world's r changes by `shift`, the tag moves with the tool.
  RegraspResult regrasp(double shift) {
    const RegraspResult r = world_.regrasp(shift);
    if (r.success) regrasped_ += shift;
    return r;
  }
  /// The world's tool: the belief's with the world's grasp.
  ToolParameters worldTool() const {
    ToolParameters t = tool_;
    if (spec_.world_radius > 0.0) t.radius = spec_.world_radius;
    t.radius += regrasped_;
    if (spec_.world_d0 > 0.0) t.d0 = spec_.world_d0;
    return t;
  }
  InPlaneGravity gravity(const Eigen::Isometry3d*) override {
    const Eigen::Vector3d g = world_.basePivot().linear().transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);
    return planeGravityFromPivotFrame(g.x(), g.y(), 0.05);
  }
  PlanAnswer plan(const PlanRequest& request) override { return planner_.plan(request); }
  ExecutedPivot executePivot(double angle, const PlanAnswer& action, const Eigen::Isometry3d* combined) override {
    if (combined) throw CombineInfeasible{"this world has no target poses"};
    return stages_.execute(stages_.prepare(angle, action, world_.gripperTPivot()), action);
  }
  std::pair<FallbackOption, FallbackOption> planFallbacks(double, const PlanAnswer&, const Eigen::Isometry3d&) override {
    throw SessionAborted{"this world has no target poses"};
  }
  void grip() override { motions_.grip(); }
  void resetToStart() override {
    grip();
    motions_.moveTo(testing::executorStartPose(), std::vector<double>(7, 0.6), 1.5, "the start pose");
  }
  void moveToJoints(const Eigen::VectorXd& joints, bool regrip) override {
    if (regrip) grip();
    motions_.moveTo(joints, std::vector<double>(7, 0.85), 3.5, "the target pose");
  }
  PoseError poseError(const Eigen::Isometry3d& target) override {
    return baxter_pivoting::poseError(kinematics_.forward(arm().q()), target);
  }
  IkSolution solveIk(const Eigen::Isometry3d& target) override {
    return solvePoseIk(kinematics_, arm().q(), target, IkSettings());
  }
  EstimateAnswer addObservation(const FrictionObservation& observation) override {
    EstimateAnswer a;
    const FrictionEstimator::AddResult added = estimator_.add(observation);
    if (added.verdict != FrictionEstimator::Verdict::kAccepted) {
      a.status = EstimateAnswer::kRefused;
      a.message = added.reason;
      return a;
    }
    const FrictionFit& fit = estimator_.estimate();
    a.status = EstimateAnswer::kAccepted;
    a.mu = fit.mu;
    a.xi = fit.xi;
    a.identified = !fit.rank_deficient;
    a.observations_used = static_cast<unsigned>(fit.observations_used);
    followEstimate();
    return a;
  }
  /// The planner node follows /pivot/friction: the new estimate, the ramp's slip once identified.
  void followEstimate() {
    const FrictionFit& fit = estimator_.estimate();
    planner_.setFriction(FrictionParameters<double>::make(fit.mu, fit.xi));
    planner_.setRampSlip(!fit.rank_deficient);
    planner_.setCoulombBound(fit.rank_deficient, fit.xi_coulomb_only);
  }

  // ---- ArmPort ----
  double clock() override { return t_; }
  void sleepUntil(double time) override {
    while (t_ < time) advance();  // strictly: a clock a rounding short of `time` has not reached it
  }
  void check() override {
    if (session_) session_->throwIfCancelled();
  }
  JointReading joints() override { return joints_; }
  void commandVelocities(const Eigen::VectorXd& qdot) override { command(kVelocityMode, qdot); }
  void commandPositions(const Eigen::VectorXd& q) override { command(kPositionMode, q); }
  void setPositionSpeedRatio(double ratio) override { arm().setSpeedRatio(ratio); }
  void gripperGo(double percent) override {
    gripperCommands.emplace_back(t_, percent);
    settle_.commanded();
    GripperCommand c;
    c.id = gripper().id();
    c.command = "go";
    c.args = "{\"position\": " + std::to_string(percent) + "}";
    c.sender = "test";
    c.sequence = ++sequence_;
    gripper().handle(c, t_);
  }
  double fingerDistance() override { return gripper().nominalDistance(); }
  double cruiseAngle(double from, double fingers_from, double stop_at) override {
    return baxter_pivoting::cruiseAngle(camera_, from, fingers_from, stop_at);
  }
  void enterStage(PivotStage stage) override {
    stageTimes.emplace_back(t_, stage);
    if (std::getenv("PIVOT_SIM_VERBOSE")) std::fprintf(stderr, "[%.3f] stage %s\n", t_, stageName(stage));
    if (session_) session_->enterStage(stage);
  }
  void note(LogLevel level, const std::string& line) override { log(level, line); }

 private:
  static ToolParameters beliefTool(const WorldSpec& spec) {
    ToolParameters t;
    if (spec.belief_radius > 0.0) t.radius = spec.belief_radius;
    return t;
  }
  SimWorld makeWorld(const WorldSpec& spec) const {
    SimLimb limb;
    limb.side = "left";
    limb.kinematics = std::make_unique<ArmKinematics>(kinematics_);
    limb.dynamics = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(testing::baxterUrdf(), "base", "left_gripper"));
    SimArmConfig arm;
    arm.names = kinematics_.jointNames();
    arm.limits = kinematics_.limits();
    arm.max_acceleration = {20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0};
    arm.velocity_error_sigma = spec.velocity_error_sigma;
    arm.seed = spec.seed;
    limb.arm = std::make_unique<SimArm>(arm, testing::executorStartPose());
    SimGripperConfig g;
    g.finger_sigma = spec.finger_sigma;
    g.finger_offset = spec.finger_offset;
    g.object_width = worldTool().d0;
    g.start_calibrated = true;
    g.seed = spec.seed + 1000;
    limb.gripper = std::make_unique<SimGripper>(g);
    std::vector<SimLimb> limbs;
    limbs.push_back(std::move(limb));
    auto tool = std::make_unique<SimTool>(worldTool(), FrictionParameters<double>::make(spec.true_mu, spec.true_xi),
                                          InertialCoupling::kRigidBody, 0.0);
    return SimWorld(std::move(limbs), 0, std::move(tool), testing::baxterTipToPivot(), true);
  }
  static ArmMotionSettings motionSettings() {
    ArmMotionSettings s;
    s.gripper = robotGripper();
    s.gripper_timing.latency = 0.05;
    s.gripper_timing.speed = 0.0833;
    return s;
  }
  PivotStagesSettings stagesSettings() const {
    PivotStagesSettings s;
    s.coupling_length = couplingLength(tool_, InertialCoupling::kRigidBody);
    s.stop_deceleration = 1200.0;
    return s;
  }
  SimArm& arm() { return *world_.limb(0).arm; }
  SimGripper& gripper() { return *world_.limb(0).gripper; }
  void command(int mode, const Eigen::VectorXd& values) {
    arm().command(mode, kinematics_.jointNames(), std::vector<double>(values.data(), values.data() + values.size()), t_);
  }
  void advance() {
    t_ += kDt;
    world_.step(kDt, t_);
    if (t_ >= next_joint_state_ - 1e-9) {
      refreshJoints();
      watchGripper();
      next_joint_state_ += kJointStatePeriod;
    }
    if (t_ >= next_frame_ - 1e-9) {
      camera_.push_back({t_, trueAngle() + std::normal_distribution<double>(0.0, spec_.tag_sigma)(rng_)});
      next_frame_ += kCameraPeriod;
    }
  }
  void refreshJoints() { joints_ = {arm().q(), arm().qd(), t_}; }
  /// The gripper's state at 100 Hz: its reported position and the pads' force (compliant pads
  /// squeezed by the true separation), its rests kept for takeContactSamples().
  void watchGripper() {
    const double force = gripForcePercent(gripper().padForce(), gripper().config().full_scale_force);
    if (auto rest = settle_.add(t_, gripper().nominalDistance(), force, gripper().moving())) rests_.push_back(*rest);
  }

  WorldSpec spec_;
  std::mt19937 rng_;
  double regrasped_ = 0.0;  ///< m, the regrasps' shifts so far (before world_: its tool reads it)
  ToolParameters tool_;  ///< the belief (config/tool.yaml): the paper's tool unless belief_radius; the world's is worldTool()
  ArmKinematics kinematics_;
  Stage1Setup setup_;
  VelocityEnvelope envelope_;
  SimWorld world_;
  ArmMotions motions_;
  PivotStages stages_;
  GraspPlanners planner_;
  FrictionEstimator estimator_;
  double calibration_bias_;  ///< m, the camera's position error in this world
  GripperSettleWatch settle_{0.1, 2e-6};
  std::vector<ContactSample> rests_;
  PivotSession* session_ = nullptr;
  double t_ = 0.0, next_joint_state_ = kJointStatePeriod, next_frame_ = kCameraPeriod;
  JointReading joints_;
  std::vector<AngleSample> camera_;
  std::uint32_t sequence_ = 0;
};

}  // namespace sim_session
}  // namespace baxter_pivoting
