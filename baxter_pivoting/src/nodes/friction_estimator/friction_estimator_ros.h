// The friction_estimator node's wrapper: parameters in, observations (one, or a replayed batch)
// into the core FrictionEstimator, estimates out on /pivot/friction, persisted to a file.
//
//   services   add_observation (AddObservation)   one observation in, the new estimate out
//              reset_friction (ResetFriction)     forget the observations; mu = xi = 0: the
//                                                 configured prior, both > 0: a new prior
//              replay_observations (ReplayObservations)  a batch (a log, a bag read back), each
//                                                 judged as by add_observation, one refit; the
//                                                 answer counts the used and the refused ones
//   publishes  friction (FrictionEstimate, latched)    at start-up and after every change
//              observations (PivotObservation)         every accepted observation, for logging
//
// Replays are a service, not a topic: a topic's queue drops a fast replay unseen (a 2000-message
// replay at 2 kHz lost 70 % through a queue of 100), a service answers for every entry.
// Observations the configuration makes physically impossible (limits in config/estimator.yaml)
// are refused with a reason; the estimate never moves for them.
#pragma once

#include <ros/ros.h>

#include <string>

#include "baxter_pivoting/AddObservation.h"
#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/Grasp.h"
#include "baxter_pivoting/PivotObservation.h"
#include "baxter_pivoting/ReplayObservations.h"
#include "baxter_pivoting/ResetFriction.h"
#include "baxter_pivoting/estimator/friction_estimator.h"
#include "friction_estimator_settings.h"

namespace baxter_pivoting {

class FrictionEstimatorRos {
 public:
  /// Reads every parameter once and restores the observations file; throws ParameterError naming
  /// a missing, invalid or unknown parameter (or a malformed observations file).
  FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  /// friction_estimator_settings.h, then refuses private keys nothing read (naming them).
  static FrictionEstimatorSettings loadSettings(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const FrictionEstimatorSettings& s);
  void restoreFromFile(const ros::NodeHandle& pnh);
  void save();
  void saveReporting(std::string* message);
  FrictionEstimate toMsg() const;
  void publish();
  bool handle(const PivotObservation& msg, std::string* message);
  bool onAdd(AddObservation::Request& req, AddObservation::Response& res);
  bool onReplay(ReplayObservations::Request& req, ReplayObservations::Response& res);
  bool onReset(ResetFriction::Request& req, ResetFriction::Response& res);
  void onGrasp(const Grasp::ConstPtr& msg);

  ros::NodeHandle nh_;
  FrictionEstimator estimator_;
  std::string file_;
  double default_stop_deceleration_;  // an observation's stop_deceleration 0 means this (release/*)
  ros::Publisher friction_pub_, observations_pub_;
  ros::ServiceServer add_srv_, reset_srv_, replay_srv_;
  ros::Subscriber grasp_sub_;
  double configured_finger_sigma_;  // m, /pivot/finger_sigma: never believed smaller
};

}  // namespace baxter_pivoting
