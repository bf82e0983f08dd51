// The words the pivot session (pivot_session.h) and the arm's motions (arm_port.h, pivot_stages.h)
// share: the goal's stages as the action's feedback names them, how a port ends a goal early, and
// what stages 1-3 report.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "baxter_pivoting/dynamics/release_model.h"

namespace baxter_pivoting {

/// Where a goal is, as the action's feedback names it: the values are PivotFeedback's STAGE_*
/// (kStartup, before the first measurement, is reported as 0 with the name "start-up checks").
enum class PivotStage : std::uint8_t {
  kMeasuring = 0,
  kPlanning = 1,
  kAccelerating = 2,
  kReleasing = 3,
  kRotating = 4,
  kObserving = 5,
  kEstimating = 6,
  kResetting = 7,
  kReaching = 8,
  kStartup = 255,
};
/// "measuring", "stage 1 accelerating", ..., "start-up checks".
const char* stageName(PivotStage stage);

/// Thrown by a port (or the session) when the goal is cancelled: it ends preempted.
struct SessionCancelled {};
/// Thrown by a port (or the session): the goal ends aborted, "aborted during <stage>: message".
struct SessionAborted {
  std::string message;
};
/// Thrown by PivotSessionPorts::executePivot before anything moves: stage 1 cannot be the reach's
/// final segment (`reason` names the limit).
struct CombineInfeasible {
  std::string reason;
};

/// What stages 1-3 did, for the observation.
struct ExecutedPivot {
  double initial_velocity = 0.0;  ///< rad/s the arm delivered
  StopProfile stop;               ///< the stop for the observation (with release_angle: the cruise's)
  Eigen::VectorXd reach_target;   ///< combined: the joints the reach ends at (else empty)
};

enum class LogLevel { kInfo, kWarn };

}  // namespace baxter_pivoting
