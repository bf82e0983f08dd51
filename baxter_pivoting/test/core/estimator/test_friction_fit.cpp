// Unit tests for the friction fit (friction_fit.h): recovery of the paper's friction from the paper's
// wrong start, a simulated Algorithm 1 run, robustness to an outlier, rank-deficient data, the
// covariance, observations under gravity (Jets through the numeric integrator), a fit that cannot
// give a finite cost.
#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "baxter_pivoting/estimator/friction_fit.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

#include "friction_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::friction_test;
using estimator_sim::GridAction;

TEST(FrictionFit, SpreadActionsTurnTheToolMeasurably) {
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi);
  for (const auto& a : spreadActions()) {
    const double turned = simulate(truth, 0.0, a.velocity, a.distance).final_angle;
    EXPECT_GT(turned, 0.4) << a.velocity << " " << a.distance;
    EXPECT_LT(turned, 0.8) << a.velocity << " " << a.distance;
  }
}

TEST(FrictionFit, EightNoiseFreeSpreadObservationsRecoverThePapersFrictionFromTheWrongStart) {
  const auto fit = fitFriction(spreadObservations(1, 0.0), wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << fit.message;
  EXPECT_LT(fit.rms, 1e-3) << fit.message;
}

TEST(FrictionFit, EightNoisySpreadObservationsFromTheWrongStart) {
  // 0.02 rad of angle noise, 20 seeds. mu must be within 10 % every time. For xi, 10 % is below
  // what 8 observations of this tool can tell at this noise (Cramer-Rao: sd of ln xi >= 0.089
  // for the best 8-action design on the grid, 0.12 for this one), so the test asks what an
  // efficient estimator delivers: the median error under 15 %, every error inside 3.5 of the
  // fit's own standard deviations, and those standard deviations honest on average.
  const auto config = wrongPriorConfig();
  std::vector<double> xi_errors;
  double sum_z2 = 0.0;
  const int seeds = 20;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const auto fit = fitFriction(spreadObservations(seed), config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    EXPECT_TRUE(fit.converged) << "seed " << seed << ": " << fit.message;
    EXPECT_FALSE(fit.rank_deficient) << fit.message;
    EXPECT_EQ(fit.observations_used, 8u);
    EXPECT_LT(fit.rms, 2 * kNoise) << fit.message;
    EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.10) << "seed " << seed << ": " << fit.message;
    ASSERT_TRUE(fit.covariance_valid);
    const double sd_ln_xi = std::sqrt(fit.covariance[3]) / fit.xi;
    const double z = std::log(fit.xi / kTrueXi) / sd_ln_xi;
    EXPECT_LT(std::abs(z), 3.5) << "seed " << seed << ": " << fit.message;
    sum_z2 += z * z;
    xi_errors.push_back(relativeError(fit.xi, kTrueXi));
  }
  std::sort(xi_errors.begin(), xi_errors.end());
  EXPECT_LT(0.5 * (xi_errors[seeds / 2 - 1] + xi_errors[seeds / 2]), 0.15);
  EXPECT_GT(sum_z2 / seeds, 0.3);
  EXPECT_LT(sum_z2 / seeds, 3.0);
}

TEST(FrictionFit, EightNoisySpreadObservationsPredictTheWholeGrid) {
  // What the planner needs: the fitted model predicts every grid action from theta0 = 0 about as
  // well as the angles can be measured, even where xi is uncertain.
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto fit = fitFriction(spreadObservations(seed), wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    const auto fitted = estimator_sim::modelWith(ToolParameters{}, fit.mu, fit.xi);
    double worst = 0.0;
    for (const auto& a : estimator_sim::paperActionGrid())
      worst = std::max(worst, std::abs(simulate(fitted, 0.0, a.velocity, a.distance).final_angle -
                                       simulate(truth, 0.0, a.velocity, a.distance).final_angle));
    EXPECT_LT(worst, 0.05) << "seed " << seed << ": " << fit.message;
  }
}

TEST(FrictionFit, EveryLossConvergesFromTheWrongStart) {
  for (const char* loss : {"none", "huber", "cauchy"}) {
    auto config = wrongPriorConfig();
    config.loss = parseLossType(loss);
    const auto fit = fitFriction(spreadObservations(7, 0.0), config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    EXPECT_TRUE(fit.converged) << loss << ": " << fit.message;
    EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << loss << ": " << fit.message;
    EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << loss << ": " << fit.message;
  }
}

TEST(FrictionFit, TheWrongPriorAloneMissesTheShorterGoals) {
  // Why Algorithm 1 needs the estimator from the paper's wrong guess (for 0.79 rad the wrong prior,
  // which believes no action reaches it, picks the farthest-reaching one, and with the true friction
  // that one happens to land within delta: the one-step search needs no estimate there).
  for (double goal : {0.52, 0.35}) {
    const GridAction first = estimator_sim::bestOneStepAction(ToolParameters{}, kWrongMu, kWrongXi, 0.0, goal);
    const double landed = estimator_sim::trueFinalAngle(ToolParameters{}, kTrueMu, kTrueXi, 0.0, first);
    EXPECT_GT(std::abs(landed - goal), 0.1) << goal;
  }
}

TEST(FrictionFit, AGrossOutlierMovesTheRobustEstimateByLessThanFivePercent) {
  auto obs = spreadObservations(3);
  auto moved = [&](LossType loss) {
    auto config = wrongPriorConfig();
    config.loss = loss;
    auto dirty_obs = obs;
    dirty_obs[4].observed_angle += 1.0;  // one misread angle
    const auto clean = fitFriction(obs, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    const auto dirty = fitFriction(dirty_obs, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    EXPECT_TRUE(std::isfinite(dirty.mu) && dirty.mu > 0 && std::isfinite(dirty.xi) && dirty.xi > 0);
    return std::max(relativeError(dirty.mu, clean.mu), relativeError(dirty.xi, clean.xi));
  };
  const double cauchy = moved(LossType::kCauchy), huber = moved(LossType::kHuber), none = moved(LossType::kNone);
  EXPECT_LT(cauchy, 0.05);
  // Huber bounds the outlier's pull but does not remove it; it must still do better than none,
  // and none must be hurt (or this test would not test the loss).
  EXPECT_LT(huber, 0.5 * none);
  EXPECT_GT(none, 0.05);
}

TEST(FrictionFit, OneObservationIsRankDeficientButGivesAFinitePositiveUsefulUpdate) {
  std::mt19937 rng(11);
  const auto config = wrongPriorConfig();
  const auto obs = observe({21.0, 0.0171}, rng);
  const auto fit = fitFriction({obs}, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(std::isfinite(fit.mu) && fit.mu > 0.0);
  EXPECT_TRUE(std::isfinite(fit.xi) && fit.xi > 0.0);
  EXPECT_TRUE(fit.rank_deficient);
  EXPECT_TRUE(std::isinf(fit.weak_direction_log_sigma) || fit.weak_direction_log_sigma > 1.0);
  EXPECT_NE(fit.message.find("unconstrained"), std::string::npos) << fit.message;
  EXPECT_NEAR(std::hypot(fit.weak_direction[0], fit.weak_direction[1]), 1.0, 1e-9);
  // Useful: the fit explains the one observation.
  EXPECT_LT(fit.rms, kNoise) << fit.message;
  // The weak direction is the one along which the prediction does not change (to first order).
  const auto predict = [&](double mu, double xi) {
    return simulate(estimator_sim::modelWith(ToolParameters{}, mu, xi), 0.0, 21.0, 0.0171).final_angle;
  };
  const double h = 1e-3;
  const double along = predict(fit.mu * std::exp(h * fit.weak_direction[0]), fit.xi * std::exp(h * fit.weak_direction[1])) -
                       predict(fit.mu, fit.xi);
  const double across = predict(fit.mu * std::exp(-h * fit.weak_direction[1]), fit.xi * std::exp(h * fit.weak_direction[0])) -
                        predict(fit.mu, fit.xi);
  EXPECT_LT(std::abs(along), 1e-3 * std::abs(across));
}

TEST(FrictionFit, RepeatingOneActionIsRankDeficient) {
  std::mt19937 rng(5);
  std::vector<FrictionObservation> obs;
  for (int i = 0; i < 6; ++i) obs.push_back(observe({14.0, 0.0179}, rng));
  const auto fit = fitFriction(obs, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(std::isfinite(fit.mu) && fit.mu > 0.0);
  EXPECT_TRUE(std::isfinite(fit.xi) && fit.xi > 0.0);
  EXPECT_TRUE(fit.rank_deficient) << fit.message;
  EXPECT_NE(fit.message.find("unconstrained"), std::string::npos) << fit.message;
}

TEST(FrictionFit, ThePriorHoldsTheDirectionTwoPivotsAtOneDistanceLeaveFree) {
  // Two goals that each pivoted once at 18.3 mm with nearly the same speed, the second landing
  // 0.03 rad past the model (finger noise): the data fix one combination of mu and xi and leave the
  // other to noise. The prior is the truth here; along the free direction the estimate must stay
  // at the prior's coordinate (the free fit went to mu / 8 and xi x 3.5 on such data, and the next
  // plan missed by 0.28 rad), and the fixed combination must still explain the angles.
  FrictionEstimatorConfig config;
  config.prior_mu = kTrueMu;
  config.prior_xi = kTrueXi;
  std::mt19937 rng(3);
  FrictionObservation a = observe({14.0, 0.0183}, rng, 0.0, 0.0);
  FrictionObservation b = observe({15.4, 0.0183}, rng, a.observed_angle, 0.0);
  b.observed_angle += 0.03;
  const auto fit = fitFriction({a, b}, config, kTrueMu, kTrueXi, kTrueMu, kTrueXi);
  ASSERT_TRUE(fit.rank_deficient) << fit.message;
  const double along = fit.weak_direction[0] * std::log(fit.mu / kTrueMu) + fit.weak_direction[1] * std::log(fit.xi / kTrueXi);
  EXPECT_LT(std::abs(along), 0.05) << fit.message;
  EXPECT_LT(fit.rms, 0.02) << fit.message;
  // The data-determined combination moved to explain the late landing.
  const double across = -fit.weak_direction[1] * std::log(fit.mu / kTrueMu) + fit.weak_direction[0] * std::log(fit.xi / kTrueXi);
  EXPECT_GT(std::abs(across), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.3) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.3) << fit.message;
}

TEST(FrictionFit, OneFingerDistanceLeavesXiPoorlyDetermined) {
  // xi enters only through c = xi (d0 - d), and with several velocities at one d the shape of
  // theta(omega0) still separates mu from c, so one distance is not exactly rank-deficient; but
  // the data then pin down the xi-like direction about 3x worse than with spread distances.
  const auto spread = fitFriction(spreadObservations(1, 0.0), wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  ASSERT_FALSE(spread.rank_deficient) << spread.message;
  for (double d : {0.0171, 0.0175, 0.0179, 0.0183, 0.0187}) {
    std::vector<FrictionObservation> obs;
    std::mt19937 rng(1);
    for (double w : {5.6, 8.4, 11.2, 14.0, 16.8, 21.0}) obs.push_back(observe({w, d}, rng, 0.0, 0.0));
    const auto fit = fitFriction(obs, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    EXPECT_TRUE(std::isfinite(fit.mu) && fit.mu > 0.0 && std::isfinite(fit.xi) && fit.xi > 0.0);
    EXPECT_GT(fit.weak_direction_log_sigma, 2.5 * spread.weak_direction_log_sigma) << "d " << d << ": " << fit.message;
    EXPECT_GT(std::abs(fit.weak_direction[1]), 0.9) << "d " << d;
  }
}

TEST(FrictionFit, DownwardPivotsRecoverTheSameFrictionAsUpwardOnes) {
  // The same spread actions mirrored: from 1.2 rad towards smaller angles (horizontal plane). The
  // model is mirror-symmetric, so the tool turns by the same amount the other way, and a fit of
  // mixed directions recovers the paper's friction as the upward-only fit does.
  std::mt19937 rng(3);
  std::vector<FrictionObservation> obs;
  const auto up = spreadActions();
  for (std::size_t i = 0; i < up.size(); ++i) {
    GridAction a = up[i];
    const bool down = i % 2 == 0;
    if (down) a.velocity = -a.velocity;
    obs.push_back(observe(a, rng, down ? 1.2 : 0.0, 0.0));
    if (down) EXPECT_LT(obs.back().observed_angle, 1.2 - 0.4) << a.velocity;
  }
  const auto fit = fitFriction(obs, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << fit.message;
  for (const auto& o : obs) EXPECT_EQ(invalidObservationReason(o, wrongPriorConfig()), "");
}

TEST(FrictionFit, TheStopsSplitIsFittedWithEachObservation) {
  // Pivots whose stop pushed the tool as Baxter's stage 1 makes it (turn 0.27 and along 0.8 of
  // theta_dot_0, up and down): with the split carried in each observation the fit recovers the
  // friction; with the split dropped (the whole push across the tool) the same data give another.
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, {});
  std::vector<FrictionObservation> with_split, without;
  const auto up = spreadActions();
  for (std::size_t i = 0; i < up.size(); ++i) {
    const bool down = i % 2 == 0;
    FrictionObservation o;
    o.start_angle = down ? 1.2 : 0.0;
    o.initial_velocity = down ? -up[i].velocity : up[i].velocity;
    o.finger_distance = up[i].distance;
    o.stop_deceleration = 1100.0;
    o.stop_turn_share = 0.27;
    o.stop_along_share = 0.8;
    o.observed_angle = simulateRelease(truth, o.start_angle, o.initial_velocity, o.finger_distance, o.stop()).final_angle;
    with_split.push_back(o);
    o.stop_turn_share = o.stop_along_share = 0.0;
    without.push_back(o);
  }
  const auto fit = fitFriction(with_split, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << fit.message;
  const auto blind = fitFriction(without, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_GT(std::max(relativeError(blind.mu, kTrueMu), relativeError(blind.xi, kTrueXi)), 0.03) << blind.message;
  EXPECT_GT(blind.rms, 3.0 * fit.rms + 1e-4);
  // Shares beyond what a pivot's stage 1 can make are refused with a reason.
  FrictionObservation bad = with_split[0];
  bad.stop_along_share = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(invalidObservationReason(bad, wrongPriorConfig()).find("stop shares"), std::string::npos);
  bad.stop_along_share = 0.8;
  bad.stop_turn_share = 40.0;
  EXPECT_NE(invalidObservationReason(bad, wrongPriorConfig()).find("stop shares"), std::string::npos);
}

namespace {
// The spread actions as Baxter's stage 1 makes them, alternately down from 1.0 rad and up from
// `up_start`, at `speed_scale` of their velocity: the stop's split (turn 0.3, along 1.1 down and
// 0.45 up) at 1100 rad/s^2, the fingers opening at `opening_speed`, stage 1's ramp as given; each
// landing from `truth`.
std::vector<FrictionObservation> splitPivots(const PivotModel<double>& truth, double up_start, double speed_scale,
                                             double opening_speed, double ramp_acceleration = 0.0,
                                             double grip_distance = 0.0) {
  std::vector<FrictionObservation> obs;
  const auto up = spreadActions();
  for (std::size_t i = 0; i < up.size(); ++i) {
    const bool down = i % 2 == 0;
    FrictionObservation o;
    o.start_angle = down ? 1.0 : up_start;
    o.initial_velocity = (down ? -1.0 : 1.0) * up[i].velocity * speed_scale;
    o.finger_distance = up[i].distance;
    o.stop_deceleration = 1100.0;
    o.stop_turn_share = 0.3;
    o.stop_along_share = down ? 1.1 : 0.45;
    o.ramp_acceleration = ramp_acceleration;
    o.grip_distance = grip_distance;
    o.observed_angle =
        simulateRelease(truth, o.start_angle, o.initial_velocity, o.finger_distance, o.stop(opening_speed)).final_angle;
    obs.push_back(o);
  }
  return obs;
}
}  // namespace

TEST(FrictionFit, TheFingersOpeningBeforeTheStopIsTheConfigsOpeningSpeed) {
  // The same split pivots, the fingers opening at 83 mm/s under the cruise's curve: fitted with
  // that opening speed (the executor's gripper/speed) the friction comes back; fitted as if the
  // tool were held until the stop, the wide-grip pivots that slipped early say otherwise.
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, {});
  FrictionEstimatorConfig config = wrongPriorConfig();
  config.opening_speed = 0.0833;
  const std::vector<FrictionObservation> obs = splitPivots(truth, 0.4, 0.7, config.opening_speed);
  const auto fit = fitFriction(obs, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << fit.message;
  FrictionEstimatorConfig held = config;
  held.opening_speed = 0.0;
  const auto blind = fitFriction(obs, held, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_GT(blind.rms, 3.0 * fit.rms + 1e-4) << blind.message;
  held.opening_speed = -1.0;
  EXPECT_THROW(held.validate(), std::invalid_argument);
}

TEST(FrictionFit, StageOnesRampSlipIsFittedWhereTheGripHoldsLess) {
  // A tool whose friction (xi 6) holds less in the closed grip (16 mm: 0.017 N m) than stage 1's
  // ramp passes (0.028 N m at 79 rad/s^2): each pivot slipped back before its release. With the
  // ramp each observation reports the fit recovers the friction; with the ramp left out
  // (FrictionEstimatorConfig::ramp_slip false, the paper's stage 1) the same data give another.
  constexpr double kXi = 6.0;
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kXi, {});
  FrictionEstimatorConfig config = wrongPriorConfig();
  config.opening_speed = 0.0833;
  config.ramp_slip = true;
  const std::vector<FrictionObservation> obs = splitPivots(truth, 0.2, 0.6, config.opening_speed, 79.0, 0.016);
  const auto fit = fitFriction(obs, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kXi), 0.01) << fit.message;
  FrictionEstimatorConfig held = config;
  held.ramp_slip = false;
  const auto blind = fitFriction(obs, held, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_GT(std::max(relativeError(blind.mu, kTrueMu), relativeError(blind.xi, kXi)), 0.1) << blind.message;
  EXPECT_GT(blind.rms, 3.0 * fit.rms + 1e-4) << blind.message;
  // Measured in the cruise instead (the camera on the gripper), the slip needs no model: fitted
  // from each observation's release angle the friction comes back too, even with the model off.
  std::vector<FrictionObservation> measured = obs;
  PivotModel<double> ramp_world = truth;
  for (FrictionObservation& o : measured) {
    o.release_angle = detail::slipDuringRamp(ramp_world, o.start_angle, o.initial_velocity, o.stop(config.opening_speed), {});
    EXPECT_GT(std::abs(o.release_angle - o.start_angle), config.min_release_slip) << "xi 6 slips in every one";
  }
  const auto seen = fitFriction(measured, held, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_LT(relativeError(seen.mu, kTrueMu), 0.01) << seen.message;
  EXPECT_LT(relativeError(seen.xi, kXi), 0.01) << seen.message;
  // A release angle within min_release_slip of the start says "held": the slip is not modelled
  // then, even with ramp_slip on (the measurement wins over the model).
  std::vector<FrictionObservation> still = obs;
  for (FrictionObservation& o : still) o.release_angle = o.start_angle + 0.5 * config.min_release_slip;
  const auto as_held = fitFriction(still, config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_NEAR(as_held.mu, blind.mu, 1e-6 * blind.mu);
  EXPECT_NEAR(as_held.xi, blind.xi, 1e-6 * blind.xi);
  // A ramp that is not a number is refused with a reason.
  FrictionObservation bad = obs[0];
  bad.ramp_acceleration = -1.0;
  EXPECT_NE(invalidObservationReason(bad, config).find("ramp"), std::string::npos);
  bad.ramp_acceleration = 79.0;
  bad.grip_distance = std::numeric_limits<double>::infinity();
  EXPECT_NE(invalidObservationReason(bad, config).find("ramp"), std::string::npos);
  bad.grip_distance = 0.016;
  bad.release_angle = std::numeric_limits<double>::infinity();
  EXPECT_NE(invalidObservationReason(bad, config).find("release angle"), std::string::npos);
  FrictionEstimatorConfig negative = config;
  negative.min_release_slip = -0.1;
  EXPECT_THROW(negative.validate(), std::invalid_argument);
}

TEST(FrictionFit, AWideGripPivotsFingerErrorPullsTheWeightedFitLess) {
  // Three firm pivots measured exactly and one at the widest grip whose fingers stood 0.1 mm wider
  // than commanded (one finger sd: half its squeeze). Weighted by the finger error the fit stays
  // near the truth; every observation counted alike, the wide one drags xi several times further.
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, {});
  std::vector<FrictionObservation> obs;
  auto add = [&](double w, double d, double d_true) {
    FrictionObservation o;
    o.initial_velocity = w;
    o.finger_distance = d;
    o.observed_angle = simulate(truth, 0.0, w, d_true).final_angle;
    obs.push_back(o);
  };
  add(21.0, 0.0171, 0.0171);
  add(16.8, 0.0175, 0.0175);
  add(21.0, 0.0179, 0.0179);
  add(12.0, 0.0187, 0.0188);
  FrictionEstimatorConfig c = wrongPriorConfig();
  c.loss = LossType::kNone;  // the wide pivot is not an outlier, only noisy
  // The tag's own error (config/estimator.yaml), the prior as strong against it as by default.
  c.angle_sigma = 0.005;
  c.prior_weight = 1.0;
  const auto alike = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  c.finger_sigma = 1e-4;
  const auto weighted = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(weighted.converged) << weighted.message;
  EXPECT_FALSE(weighted.rank_deficient) << weighted.message;
  EXPECT_LT(relativeError(weighted.xi, kTrueXi), 0.5 * relativeError(alike.xi, kTrueXi))
      << "weighted " << weighted.message << "; alike " << alike.message;
  EXPECT_LT(relativeError(weighted.mu, kTrueMu), 0.05) << weighted.message;
}

TEST(FrictionFit, TheFingerWeightedFitIsTheSameFromEveryStart) {
  // The weights depend on the estimate, so they are iterated to a standstill: observations added
  // one at a time (each fit starting from the last) and restored at once after a restart (one fit
  // from the prior) end at the same estimate.
  FrictionEstimatorConfig c = wrongPriorConfig();
  c.finger_sigma = 1e-4;
  const auto obs = spreadObservations(11);
  FrictionEstimator live(c), restarted(c);
  for (const auto& o : obs) ASSERT_EQ(live.add(o).verdict, FrictionEstimator::Verdict::kAccepted);
  ASSERT_TRUE(restarted.restore(kWrongMu, kWrongXi, obs).empty());
  EXPECT_NEAR(restarted.estimate().mu / live.estimate().mu, 1.0, 1e-7);
  EXPECT_NEAR(restarted.estimate().xi / live.estimate().xi, 1.0, 1e-6);
}

TEST(FrictionFit, AHeavyTailedPriorStopsPullingOnceTheDataFixBoth) {
  // Fig. 9's two attempts, noise-free, from the paper's wrong guess as the prior (2.5-3 prior sd
  // from the truth at the node's prior_weight): a Gaussian prior still pulls xi several per cent
  // toward 1; a Cauchy one leaves the data's answer. With one observation (a direction free) both
  // give the prior's point on the data's curve.
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, {});
  std::vector<FrictionObservation> obs(2);
  obs[0].initial_velocity = 20.3;
  obs[0].finger_distance = 0.0183;
  obs[0].observed_angle = simulate(truth, 0.0, 20.3, 0.0183).final_angle;
  obs[1].start_angle = obs[0].observed_angle;
  obs[1].initial_velocity = 5.4;
  obs[1].finger_distance = 0.0171;
  obs[1].observed_angle = simulate(truth, obs[1].start_angle, 5.4, 0.0171).final_angle;
  FrictionEstimatorConfig c = wrongPriorConfig();
  c.angle_sigma = 0.005;
  c.prior_weight = 1.0;
  const auto gaussian = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  c.prior_loss = LossType::kCauchy;
  const auto heavy = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_FALSE(heavy.rank_deficient) << heavy.message;
  EXPECT_GT(relativeError(gaussian.xi, kTrueXi), 0.03) << gaussian.message;
  EXPECT_LT(relativeError(heavy.xi, kTrueXi), 0.015) << heavy.message;
  EXPECT_LT(relativeError(heavy.mu, kTrueMu), 0.01) << heavy.message;
  const std::vector<FrictionObservation> one(obs.begin(), obs.begin() + 1);
  const auto heavy_one = fitFriction(one, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  c.prior_loss = LossType::kNone;
  const auto gaussian_one = fitFriction(one, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(heavy_one.rank_deficient);
  EXPECT_NEAR(heavy_one.xi / gaussian_one.xi, 1.0, 0.05) << heavy_one.message << "; " << gaussian_one.message;
  EXPECT_NEAR(heavy_one.mu / gaussian_one.mu, 1.0, 0.05) << heavy_one.message << "; " << gaussian_one.message;
}

TEST(FrictionFit, NoObservationsGiveThePrior) {
  const auto fit = fitFriction({}, wrongPriorConfig(), kWrongMu, kWrongXi, 0.5, 50.0);
  EXPECT_DOUBLE_EQ(fit.mu, kWrongMu);
  EXPECT_DOUBLE_EQ(fit.xi, kWrongXi);
  EXPECT_TRUE(fit.rank_deficient);
  EXPECT_TRUE(fit.covariance_valid);
  EXPECT_GT(fit.covariance[0], 0.0);
  EXPECT_GT(fit.covariance[3], 0.0);
}

TEST(FrictionFit, CovarianceShrinksAsObservationsAreAdded) {
  // The uncertainty area, det of the covariance of (ln mu, ln xi), must shrink with every
  // observation (single variances may trade off while the linearisation point moves).
  FrictionEstimator estimator(wrongPriorConfig());
  auto logDet = [](const FrictionFit& f) {
    const double det = f.covariance[0] * f.covariance[3] - f.covariance[1] * f.covariance[2];
    return std::log(det / (f.mu * f.mu * f.xi * f.xi));
  };
  const FrictionFit prior = estimator.estimate();
  double previous = logDet(prior);
  for (const auto& o : spreadObservations(9)) {
    ASSERT_EQ(estimator.add(o).verdict, FrictionEstimator::Verdict::kAccepted);
    ASSERT_TRUE(estimator.estimate().covariance_valid);
    const double now = logDet(estimator.estimate());
    EXPECT_LT(now, previous) << estimator.estimate().message;
    previous = now;
  }
  const auto& f = estimator.estimate();
  EXPECT_LT(f.covariance[0] / (f.mu * f.mu), 0.01 * prior.covariance[0] / (prior.mu * prior.mu));
  EXPECT_LT(f.covariance[3] / (f.xi * f.xi), 0.01 * prior.covariance[3] / (prior.xi * prior.xi));
}

TEST(FrictionFit, ObservationsUnderGravityGoThroughTheNumericIntegrator) {
  // A vertical plane (g_p = -9.81 m/s^2, the tool hanging at theta = 0): the prediction is the RK4
  // integrator with its stop event, differentiated with Jets.
  const InPlaneGravity gravity{-9.81, 0.0};
  std::mt19937 rng(21);
  std::vector<FrictionObservation> obs;
  for (const auto& a : spreadActions()) obs.push_back(observe(a, rng, 0.0, 0.0, gravity));
  const auto fit = fitFriction(obs, wrongPriorConfig(), kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_LT(relativeError(fit.mu, kTrueMu), 0.01) << fit.message;
  EXPECT_LT(relativeError(fit.xi, kTrueXi), 0.01) << fit.message;
  // And the gravity changes the prediction, so this really is not the horizontal closed form.
  const auto flat = simulate(estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi), 0.0, 21.0, 0.0171);
  EXPECT_GT(std::abs(flat.final_angle - obs[0].observed_angle), 0.02);
}

TEST(FrictionFit, BoundsHoldEvenWhenTheDataAskForMore) {
  auto config = wrongPriorConfig();
  config.xi_min = 0.5;
  config.xi_max = 5.0;  // the truth (12) is outside
  const auto fit = fitFriction(spreadObservations(2), config, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_LE(fit.xi, 5.0 * (1 + 1e-9));
  EXPECT_GE(fit.xi, 0.5 * (1 - 1e-9));
  EXPECT_GE(fit.mu, config.mu_min * (1 - 1e-9));
  EXPECT_LE(fit.mu, config.mu_max * (1 + 1e-9));
}

TEST(FrictionFit, AFitStuckOnTheLowXiPlateauLooksAlongItsFreeDirection) {
  // Two pivots the simulated Baxter made (2026-12-24) in a world of mu 0.01136, xi 17.96 (2x and
  // 1.5x the paper's), from the paper's guess: at 18.3 mm, then at 17.1 mm. After the first the
  // estimate sits at xi ~1, where the Coulomb term moves no angle: ln xi has no gradient there,
  // and a fit from it alone went further down (xi 0.08, rms 0.016 rad) and said identified. The
  // fits from starts along the free direction find the data's basin.
  FrictionEstimatorConfig c = wrongPriorConfig();  // as config/estimator.yaml
  c.prior_weight = 1.0;
  c.prior_loss = LossType::kCauchy;
  c.angle_sigma = 0.005;
  c.finger_sigma = 0.0001;
  c.opening_speed = 0.0833;
  auto pivot = [](double start, double velocity, double d, double observed, double deceleration, double turn,
                  double along, double ramp, double release) {
    FrictionObservation o;
    o.start_angle = start;
    o.initial_velocity = velocity;
    o.finger_distance = d;
    o.observed_angle = observed;
    o.stop_deceleration = deceleration;
    o.stop_turn_share = turn;
    o.stop_along_share = along;
    o.ramp_acceleration = ramp;
    o.grip_distance = 0.016;
    o.release_angle = release;
    return o;
  };
  const std::vector<FrictionObservation> pivots{
      pivot(0.00040118, 20.3275, 0.0183, 0.330257, 1316.72, 0.222639, 0.135583, 78.2343, -0.0010976),
      pivot(0.330059, 18.06987, 0.0171, 0.557942, 1168.87, 0.240556, 0.381044, 76.9213, 0.329182)};
  for (const bool look : {true, false}) {
    FrictionEstimatorConfig k = c;
    if (!look) k.identifiability_log_sigma = 1e9;  // every direction counted as fixed: no second look
    FrictionEstimator estimator(k);
    ASSERT_EQ(estimator.add(pivots[0]).verdict, FrictionEstimator::Verdict::kAccepted);
    EXPECT_TRUE(estimator.estimate().rank_deficient) << "one pivot leaves a direction free";
    EXPECT_LT(estimator.estimate().xi, 2.0) << estimator.estimate().message;
    ASSERT_EQ(estimator.add(pivots[1]).verdict, FrictionEstimator::Verdict::kAccepted);
    const FrictionFit& fit = estimator.estimate();
    if (look) {
      EXPECT_FALSE(fit.rank_deficient) << fit.message;
      EXPECT_LT(relativeError(fit.mu, 0.01136), 0.1) << fit.message;
      EXPECT_LT(relativeError(fit.xi, 17.964), 0.25) << fit.message;
      EXPECT_LT(fit.rms, 0.002) << fit.message;
      EXPECT_LT(fitObjective(pivots, c, kWrongMu, kWrongXi, fit.mu, fit.xi),
                fitObjective(pivots, c, kWrongMu, kWrongXi, 0.01363, 0.083));
    } else {
      EXPECT_LT(fit.xi, 1.0) << fit.message;
      EXPECT_GT(fit.rms, 0.01) << fit.message;
    }
  }
}

TEST(FrictionFit, PreviousEstimateAsCentreAlsoConverges) {
  auto config = wrongPriorConfig();
  config.prior_centre = PriorCentre::kPreviousEstimate;
  FrictionEstimator estimator(config);
  for (const auto& o : spreadObservations(4, 0.0)) estimator.add(o);
  EXPECT_LT(relativeError(estimator.estimate().mu, kTrueMu), 0.02) << estimator.estimate().message;
  EXPECT_LT(relativeError(estimator.estimate().xi, kTrueXi), 0.02) << estimator.estimate().message;
}

TEST(FrictionFitFailure, ANonFiniteCostIsNotConvergedAndReturnsTheStart) {
  auto o = goodObservation();
  o.observed_angle = 1e300;  // residual 5e301 sigma: the squared cost overflows
  const auto c = config();
  const FrictionFit fit = fitFriction({o}, c, c.prior_mu, c.prior_xi, 0.006, 12.0);
  EXPECT_FALSE(fit.converged) << fit.message;
  EXPECT_TRUE(fit.failed) << fit.message;
  EXPECT_FALSE(fit.covariance_valid);
  EXPECT_DOUBLE_EQ(fit.mu, 0.006);
  EXPECT_DOUBLE_EQ(fit.xi, 12.0);
  EXPECT_NE(fit.message.find("failed"), std::string::npos) << fit.message;
}

namespace {
// A pivot in a world whose fingers stand N(0, finger_sd) off the commanded distance (kept in
// contact), its landing read with the tag's 5 mrad.
FrictionObservation noisyFingerObservation(const GridAction& a, double finger_sd, std::mt19937& rng) {
  std::normal_distribution<double> finger(0.0, finger_sd), tag(0.0, 0.005);
  const double d = std::min(a.distance + finger(rng), ToolParameters{}.d0 - 5e-5);
  FrictionObservation o;
  o.initial_velocity = a.velocity;
  o.finger_distance = a.distance;
  o.observed_angle = estimator_sim::trueFinalAngle(ToolParameters{}, kTrueMu, kTrueXi, 0.0, {a.velocity, d}) + tag(rng);
  return o;
}

struct Coverage {
  int covered = 0, runs = 0;
  int covered_unwidened = 0;  ///< by the covariance before the noise scale widened it
  double median_scale = 0.0;
};

// How often the fit's 2-sigma interval of xi holds the world's, over `runs` seeds of the spread
// actions twice, with the fingers' true repeatability `world_sd` and the believed 0.1 mm.
Coverage xiCoverage(double world_sd, int runs) {
  Coverage out;
  std::vector<double> scales;
  for (int seed = 1; seed <= runs; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::vector<FrictionObservation> obs;
    for (int k = 0; k < 2; ++k)
      for (const auto& a : spreadActions()) obs.push_back(noisyFingerObservation(a, world_sd, rng));
    FrictionEstimatorConfig c = wrongPriorConfig();
    c.angle_sigma = 0.005;
    c.finger_sigma = 1e-4;
    c.prior_weight = 1.0;
    c.prior_loss = LossType::kCauchy;
    const FrictionFit fit = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
    EXPECT_TRUE(fit.covariance_valid) << fit.message;
    const double sd = std::sqrt(fit.covariance[3]), scale = std::max(1.0, fit.noise_scale);
    out.covered += std::abs(fit.xi - kTrueXi) <= 2.0 * sd;
    out.covered_unwidened += std::abs(fit.xi - kTrueXi) <= 2.0 * sd / scale;
    ++out.runs;
    scales.push_back(fit.noise_scale);
  }
  std::sort(scales.begin(), scales.end());
  out.median_scale = scales[scales.size() / 2];
  return out;
}
}  // namespace

TEST(FrictionFit, TheReportedUncertaintyCoversXiWhenTheFingersAreNoisierThanBelieved) {
  // Fingers three times less repeatable than the estimator believes (0.3 mm against 0.1 mm): the
  // residuals say so, the noise scale rises above 1 and widens the covariance until its 2-sigma
  // interval of xi holds the world's value in at least 9 of 10 runs.
  const Coverage noisy = xiCoverage(3e-4, 20);
  EXPECT_GT(noisy.median_scale, 1.3);
  EXPECT_GE(noisy.covered, 18) << noisy.covered << "/" << noisy.runs << " runs";
  EXPECT_LT(noisy.covered_unwidened, 16) << "the premise: the believed noise alone under-covers";
  std::printf("xi's 2-sigma interval held the world's in %d/%d runs (%d/%d without the noise scale, median %.2f)\n",
              noisy.covered, noisy.runs, noisy.covered_unwidened, noisy.runs, noisy.median_scale);
  // As believed, the scale stays near 1: nothing is widened for nothing.
  const Coverage believed = xiCoverage(1e-4, 20);
  EXPECT_LT(believed.median_scale, 1.3);
  EXPECT_GE(believed.covered, 18) << believed.covered << "/" << believed.runs << " runs";
}

TEST(FrictionFit, TheNoiseScaleHasThePriorOfTheBelievedNoise) {
  EXPECT_DOUBLE_EQ(noiseScale({}), 1.0);
  EXPECT_DOUBLE_EQ(noiseScale({1.0, 1.0, 1.0}), 1.0);
  // One residual of 3 sd among none else: sqrt((3 + 9) / 4) = 1.73, not 3.
  EXPECT_NEAR(noiseScale({3.0}), std::sqrt(12.0 / 4.0), 1e-12);
  EXPECT_NEAR(noiseScale({2.0, 2.0, 2.0, 2.0, 2.0, 2.0}), std::sqrt((3.0 + 24.0) / 9.0), 1e-12);
  // A fit of two parameters took two degrees of freedom from the residuals: six carry four.
  EXPECT_NEAR(noiseScale({2.0, 2.0, 2.0, 2.0, 2.0, 2.0}, 2.0), std::sqrt((3.0 + 24.0) / 7.0), 1e-12);
  // Two observations fitted exactly by two parameters say nothing about the noise: as believed.
  EXPECT_DOUBLE_EQ(noiseScale({0.0, 0.0}, 2.0), 1.0);
}

TEST(FrictionFit, TheFitCountsTheParametersItTookFromTheResiduals) {
  // Spread actions identify both parameters (the prior's weight 1 per ln unit is small beside
  // them): nearly two fitted; no observation, none.
  FrictionEstimatorConfig c = wrongPriorConfig();
  c.prior_weight = 1.0;
  const FrictionFit fit = fitFriction(spreadObservations(1), c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  EXPECT_GT(fit.fitted_parameters, 1.5) << fit.message;
  EXPECT_LE(fit.fitted_parameters, 2.0);
  EXPECT_DOUBLE_EQ(fitFriction({}, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi).fitted_parameters, 0.0);
}

namespace {
/// An observation of a world with no viscous friction (the MuJoCo world's Eq. 4 fit: mu_eff ~0,
/// xi_eff 15.4 N), noise-free.
FrictionObservation coulombObservation(double start, double velocity, double distance) {
  FrictionObservation o;
  o.start_angle = start;
  o.initial_velocity = velocity;
  o.finger_distance = distance;
  const auto world = estimator_sim::modelWith(ToolParameters{}, 1e-5, 15.4, {});
  o.observed_angle = simulate(world, start, velocity, distance).final_angle;
  return o;
}
}  // namespace

TEST(FrictionFit, TheCoulombOnlyBeliefIsTheXiTheDataGiveWithNoViscousFriction) {
  // Without observations: the prior's xi. From one safe first pivot of a Coulomb-only world the
  // Coulomb-only xi is that world's, though the fit itself (the prior decides the free direction)
  // explains the pivot by viscous friction near the guess's xi.
  const FrictionEstimatorConfig c = wrongPriorConfig();
  EXPECT_DOUBLE_EQ(fitFriction({}, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi).xi_coulomb_only, kWrongXi);
  EXPECT_DOUBLE_EQ(coulombOnlyXi({}, c, kWrongMu, kWrongXi), kWrongXi);
  const FrictionObservation first = coulombObservation(0.0, 5.3, 0.0171);
  ASSERT_GT(first.observed_angle, 0.05);
  const FrictionFit fit = fitFriction({first}, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  ASSERT_TRUE(fit.rank_deficient) << fit.message;
  EXPECT_LT(fit.xi, 3.0) << fit.message;
  EXPECT_NEAR(fit.xi_coulomb_only, 15.4, 0.02 * 15.4) << fit.message;
  // In the paper's world (mu 0.00568, xi 11.976) the Coulomb-only xi overstates xi (the viscous
  // torque is taken for Coulomb torque): a looser bound where the viscous term is real.
  std::mt19937 rng(1);
  const FrictionObservation paper = observe({5.3, 0.0171}, rng, 0.0, 0.0);
  EXPECT_GT(coulombOnlyXi({paper}, c, kWrongMu, kWrongXi), kTrueXi);
}

TEST(FrictionFit, TheFreeDirectionIsNotHeldWhereHoldingItMissesTheData) {
  // A Coulomb-only world leaves ln mu free (below ~1e-4 the viscous torque moves no angle), and
  // holding the guess's coordinate along it (mu 0.1, 9 ln units away) missed its landings by
  // 1 rad: the data's robust loss saturates while the hold does not. The fit must keep explaining
  // the pivots (a safe first one and a fast one at another grip) and find the world's xi.
  const FrictionEstimatorConfig c = wrongPriorConfig();
  const std::vector<FrictionObservation> obs{coulombObservation(0.0, 5.3, 0.0171),
                                             coulombObservation(0.09, 18.6, 0.0175)};
  const FrictionFit fit = fitFriction(obs, c, kWrongMu, kWrongXi, kWrongMu, kWrongXi);
  // The hold still moves along the free direction as far as the data allow (kHoldMaxCost): xi
  // comes out ~12 % low, mu ~2e-4, still negligible against the Coulomb torque.
  EXPECT_LT(fit.rms, 0.01) << fit.message;
  EXPECT_NEAR(fit.xi, 15.4, 0.15 * 15.4) << fit.message;
  EXPECT_LT(fit.mu, 1e-3) << fit.message;
}
