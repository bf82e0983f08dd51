// The friction_estimator node's wrapper: parameters in, observations (service and replay topic)
// into the core FrictionEstimator, estimates out on /pivot/friction, persisted to a file.
//
//   services   add_observation (AddObservation)   one observation in, the new estimate out
//              reset_friction (ResetFriction)     forget the observations; mu = xi = 0: the
//                                                 configured prior, both > 0: a new prior
//   subscribes replay_observations (PivotObservation)  the same as add_observation (logs, replays)
//   publishes  friction (FrictionEstimate, latched)    at start-up and after every change
//              observations (PivotObservation)         every accepted observation, for logging
//
// Replays come in on a different topic than the accepted ones go out on, so that a recorder
// replaying `observations` into `replay_observations` can never feed the node its own output.
#pragma once

#include <ros/ros.h>

#include <string>

#include "baxter_pivoting/AddObservation.h"
#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/PivotObservation.h"
#include "baxter_pivoting/ResetFriction.h"
#include "baxter_pivoting/estimator/friction_estimator.h"

namespace baxter_pivoting {

class FrictionEstimatorRos {
 public:
  /// Reads every parameter once and restores the observations file; throws ParameterError naming
  /// a missing or invalid parameter (or a malformed observations file).
  FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  static FrictionEstimatorConfig loadConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  void restoreFromFile(const ros::NodeHandle& pnh);
  void save();
  void saveReporting(std::string* message);
  FrictionEstimate toMsg() const;
  void publish();
  bool handle(const PivotObservation& msg, std::string* message);
  bool onAdd(AddObservation::Request& req, AddObservation::Response& res);
  void onReplay(const PivotObservation::ConstPtr& msg);
  bool onReset(ResetFriction::Request& req, ResetFriction::Response& res);

  ros::NodeHandle nh_;
  FrictionEstimator estimator_;
  std::string file_;
  ros::Publisher friction_pub_, observations_pub_;
  ros::Subscriber replay_sub_;
  ros::ServiceServer add_srv_, reset_srv_;
};

}  // namespace baxter_pivoting
