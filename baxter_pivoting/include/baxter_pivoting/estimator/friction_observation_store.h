// Persistence of the estimator's observations in a small YAML file, so that the estimate for a
// tool survives a restart of the node. The file holds the prior (as set by the last reset) and
// every accepted observation, one flow mapping per line:
//
//   prior: {mu: 0.1, xi: 1}
//   observations:
//     - {start_angle: 0, initial_velocity: 21, finger_distance: 0.0171, gravity: 0,
//        gravity_direction: 0, observed_angle: 0.554, weight: 1}
//
// (each observation on ONE line). It is plain YAML (python's yaml.safe_load reads it); the reader
// here accepts exactly what the writer produces, which keeps the core free of a YAML library.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_estimator.h"

namespace baxter_pivoting {

struct StoredFriction {
  double prior_mu = 0.0, prior_xi = 0.0;
  std::vector<FrictionObservation> observations;
  std::vector<int> lines;  ///< the file line of each observation (filled by the loader)
};

struct ObservationStoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `data` to `path` atomically (a temporary file renamed over it); throws
/// ObservationStoreError when the file cannot be written.
void saveFrictionObservations(const std::string& path, const StoredFriction& data);

/// Reads a file written by saveFrictionObservations; throws ObservationStoreError naming the file
/// and line when it cannot be read or is malformed.
StoredFriction loadFrictionObservations(const std::string& path);

/// Throws ObservationStoreError naming the file and line of the first stored observation that
/// `estimator` would refuse (invalid, or unusable): such a file is refused whole, never thinned
/// silently (it holds only accepted observations, so a refused one means damage or new limits).
void checkStoredObservations(const std::string& path, const StoredFriction& data, const FrictionEstimator& estimator);

}  // namespace baxter_pivoting
