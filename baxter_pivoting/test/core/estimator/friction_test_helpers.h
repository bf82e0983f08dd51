// Shared set-ups of the friction estimator's tests: the paper's friction and its wrong guess,
// observations spread over the grid, and the input checks' good observation, configurations and
// expectations (nothing changes when an observation is invalid).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

namespace baxter_pivoting {
namespace friction_test {

using estimator_sim::GridAction;

constexpr double kTrueMu = 0.00568, kTrueXi = 11.976;  // the paper's pre-estimated friction
constexpr double kWrongMu = 0.1, kWrongXi = 1.0;       // the paper's wrong initial guess
constexpr double kNoise = 0.02;                        // rad

/// The paper's wrong guess as both prior and start: the worst case the issue asks for.
inline FrictionEstimatorConfig wrongPriorConfig() {
  FrictionEstimatorConfig c;
  c.prior_mu = kWrongMu;
  c.prior_xi = kWrongXi;
  return c;
}

inline FrictionObservation observe(const GridAction& a, std::mt19937& rng, double start = 0.0, double noise = kNoise,
                                   const InPlaneGravity& gravity = {}) {
  std::normal_distribution<double> n(0.0, noise);
  FrictionObservation o;
  o.start_angle = start;
  o.initial_velocity = a.velocity;
  o.finger_distance = a.distance;
  o.gravity = gravity;
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, gravity);
  o.observed_angle = simulate(truth, start, a.velocity, a.distance).final_angle + n(rng);
  return o;
}

/// Eight actions spread over the paper's grid: every finger distance, the upper half of the
/// velocities. With this tool the final angle depends on xi only weakly (d theta / d ln xi is at
/// most 0.16 rad over the whole grid, against 0.72 rad for ln mu), and slow pivots turn the tool
/// by less than the 0.02 rad noise says anything about; fast ones carry the information.
inline std::vector<GridAction> spreadActions() {
  return {{21.0, 0.0171}, {16.8, 0.0171}, {21.0, 0.0175}, {21.0, 0.0179},
          {21.0, 0.0183}, {16.8, 0.0183}, {21.0, 0.0187}, {12.6, 0.0187}};
}

inline std::vector<FrictionObservation> spreadObservations(unsigned seed, double noise = kNoise) {
  std::mt19937 rng(seed);
  std::vector<FrictionObservation> obs;
  for (const auto& a : spreadActions()) obs.push_back(observe(a, rng, 0.0, noise));
  return obs;
}

inline double relativeError(double x, double truth) { return std::abs(x - truth) / truth; }

// ---- the input checks
using Verdict = FrictionEstimator::Verdict;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

inline FrictionObservation goodObservation() {
  FrictionObservation o;
  o.start_angle = 0.0;
  o.initial_velocity = 21.0;
  o.finger_distance = 0.0171;
  // The paper's friction would give 0.554 rad.
  o.observed_angle = 0.55;
  return o;
}

inline FrictionEstimatorConfig config() {
  FrictionEstimatorConfig c;
  c.prior_mu = 0.1;
  c.prior_xi = 1.0;
  return c;
}

/// Adds `bad` to an estimator holding one good observation; checks nothing changed.
inline void expectInvalid(const FrictionObservation& bad, const std::string& fragment) {
  FrictionEstimator e(config());
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  const auto r = e.add(bad);
  EXPECT_EQ(r.verdict, Verdict::kInvalid) << r.reason;
  EXPECT_NE(r.reason.find(fragment), std::string::npos) << r.reason;
  EXPECT_EQ(e.observations().size(), 1u);
  EXPECT_EQ(e.rejectedCount(), 0u);
  EXPECT_EQ(e.estimate().mu, before.mu);
  EXPECT_EQ(e.estimate().xi, before.xi);
}

/// The node's limits for the paper's set-up: the planner's 15 rad/s grid with a margin, the
/// gripper's 16 mm closed separation, the 0..1.75 rad state range widened by 1 rad.
inline FrictionEstimatorConfig limitedConfig() {
  FrictionEstimatorConfig c = config();
  c.limits.max_initial_velocity = 22.5;
  c.limits.min_finger_distance = 0.016;
  c.limits.max_finger_distance = 0.0577;
  c.limits.min_angle = -1.0;
  c.limits.max_angle = 2.75;
  c.limits.max_weight = 100.0;
  return c;
}

inline void expectRefused(FrictionEstimatorConfig c, const FrictionObservation& bad, const std::string& fragment) {
  FrictionEstimator e(c);
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  const auto r = e.add(bad);
  EXPECT_EQ(r.verdict, Verdict::kInvalid) << fragment;
  EXPECT_NE(r.reason.find(fragment), std::string::npos) << r.reason;
  EXPECT_EQ(e.observations().size(), 1u);
  EXPECT_EQ(e.estimate().mu, before.mu);
  EXPECT_EQ(e.estimate().xi, before.xi);
  EXPECT_EQ(e.estimate().rms, before.rms);
}

}  // namespace friction_test
}  // namespace baxter_pivoting
