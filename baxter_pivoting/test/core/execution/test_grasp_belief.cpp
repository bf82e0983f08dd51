// Unit tests for the grasp belief (grasp_belief.h): d0 from where the gripper's force rises, the
// rests of a settling gripper, when a measurement replaces the configuration, a regrasp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "baxter_pivoting/execution/grasp_belief.h"

using namespace baxter_pivoting;

namespace {
// Pads of 10 kN/m read on a 40 N scale: 0.25 % per 0.01 mm of squeeze.
constexpr double kPercentPerMetre = 10000.0 / 40.0 * 100.0;
std::vector<ContactSample> rests(double d0, double sigma, unsigned n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0.0, sigma);
  std::vector<ContactSample> out;
  const double grips[] = {0.016, 0.0171, 0.0175, 0.0179, 0.0183};
  for (unsigned i = 0; i < n; ++i) {
    const double nominal = grips[i % 5];
    const double truth = nominal + e(rng);  // the finger error is in the true separation
    out.push_back({nominal, std::max(0.0, kPercentPerMetre * (d0 - truth))});
  }
  return out;
}
GraspOffsetReading radiusReading(double r, double sigma) {
  GraspOffsetReading g;
  g.measured = true;
  g.radius = r;
  g.sigma = sigma;
  return g;
}
GraspOffsetReading notMeasured(const std::string& why) {
  GraspOffsetReading g;
  g.message = why;
  return g;
}
}  // namespace

TEST(FingerContact, TheForceRisingAtD0IsFoundWithinTheFingerError) {
  int within = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const FingerContactFit fit = fitFingerContact(rests(0.0192, 0.0001, 10, seed), 1.0, 99.0, 0.0001);
    ASSERT_TRUE(fit.valid) << fit.message;
    EXPECT_GT(fit.sigma, 0.0);
    if (std::abs(fit.d0 - 0.0192) < 2.0 * fit.sigma) ++within;
    EXPECT_NEAR(fit.d0, 0.0192, 0.0002) << seed;
  }
  EXPECT_GE(within, 17);  // 2 sigma covers ~95 %
}

TEST(FingerContact, SaturatedAndUntouchedRestsSayNothing) {
  // Every rest beyond d0 (no force) or saturated: no fit.
  std::vector<ContactSample> s = {{0.020, 0.0}, {0.021, 0.0}, {0.016, 100.0}, {0.0165, 100.0}};
  const FingerContactFit fit = fitFingerContact(s, 1.0, 99.0, 0.0001);
  EXPECT_FALSE(fit.valid);
  EXPECT_EQ(fit.samples, 0u);
}

TEST(GripperSettle, OneSamplePerRestAveragedOverIt) {
  GripperSettleWatch w(0.1, 0.05);
  int samples = 0;
  ContactSample last;
  for (int i = 0; i < 100; ++i) {  // 100 Hz: moving, then at rest at 20 %, moving, at rest at 30 %
    const double t = 0.01 * i;
    const bool moving = i < 10 || (i >= 50 && i < 60);
    const double position = i < 50 ? 20.0 : 30.0;
    if (auto s = w.add(t, position, i < 50 ? 40.0 : 30.0 + (i % 2), moving)) {
      ++samples;
      last = *s;
    }
  }
  EXPECT_EQ(samples, 2);
  EXPECT_DOUBLE_EQ(last.distance, 30.0);
  EXPECT_NEAR(last.force, 30.5, 0.1);
}

TEST(GraspBelief, AMeasuredGraspThatDisagreesReplacesTheConfigurationAndAnAgreeingOneDoesNot) {
  GraspBeliefConfig c;  // r 0.084, d0 0.0189
  GraspBelief b(c);
  EXPECT_FALSE(b.observeRadius(radiusReading(0.0845, 0.001)));  // within 2 sigma: the configuration stays
  EXPECT_FALSE(b.state().radius_measured);
  EXPECT_DOUBLE_EQ(b.state().measured_radius, 0.0845);
  EXPECT_TRUE(b.observeRadius(radiusReading(0.104, 0.001)));
  EXPECT_FALSE(b.noteWarns());  // news, not a warning
  EXPECT_TRUE(b.state().radius_measured);
  EXPECT_DOUBLE_EQ(b.state().radius, 0.104);
  EXPECT_DOUBLE_EQ(b.state().applied(ToolParameters{}).radius, 0.104);

  EXPECT_TRUE(b.addContacts(rests(0.0192, 0.0001, 12, 3)));
  EXPECT_TRUE(b.state().d0_measured);
  EXPECT_NEAR(b.state().d0, 0.0192, 0.0001);
  EXPECT_LE(b.state().d0_sigma, c.max_d0_sigma);
}

TEST(GraspBelief, TooUncertainOrMissingMeasurementsLeaveTheConfigurationSayingWhy) {
  GraspBelief b(GraspBeliefConfig{});
  EXPECT_FALSE(b.observeRadius(radiusReading(0.104, 0.01)));  // sigma 1 cm > 3 mm
  EXPECT_NE(b.note().find("max_radius_sigma"), std::string::npos) << b.note();
  EXPECT_TRUE(b.noteWarns());
  EXPECT_FALSE(b.observeRadius(notMeasured("no tag position over the still window")));
  EXPECT_NE(b.note().find("no tag position"), std::string::npos) << b.note();
  EXPECT_NE(b.note().find("tool/radius"), std::string::npos) << b.note();
  // A gripper that reports no force.
  EXPECT_FALSE(b.addContacts({{0.017, 0.0}, {0.018, 0.0}, {0.016, 0.0}}));
  EXPECT_NE(b.state().message.find("no force"), std::string::npos) << b.state().message;
  EXPECT_NE(b.note().find("tool/d0"), std::string::npos) << b.note();
  EXPECT_TRUE(b.noteWarns());
  EXPECT_DOUBLE_EQ(b.state().d0, GraspBeliefConfig{}.d0);
}

TEST(GraspBelief, ARegraspDropsTheForceSamplesOfTheOldPlace) {
  GraspBelief b(GraspBeliefConfig{});
  b.observeRadius(radiusReading(0.084, 0.001));
  b.addContacts(rests(0.0192, 0.0001, 12, 5));
  ASSERT_TRUE(b.state().d0_measured);
  // Gripped 1.5 cm further out, where the tool is thinner: the old rests no longer apply.
  EXPECT_TRUE(b.observeRadius(radiusReading(0.099, 0.001)));
  EXPECT_NE(b.note().find("grasp moved"), std::string::npos) << b.note();
  EXPECT_FALSE(b.state().d0_measured);
  b.addContacts(rests(0.0186, 0.0001, 12, 6));
  EXPECT_NEAR(b.state().d0, 0.0186, 0.0001);
}

TEST(GraspBelief, AgreeingReadingsKeepTheIdenticalRadiusAndItsSigma) {
  GraspBelief b(GraspBeliefConfig{});  // configured 0.084, radius_hold 0.5 sigma
  EXPECT_TRUE(b.observeRadius(radiusReading(0.104, 0.0015)));
  const double held = b.state().radius;
  EXPECT_DOUBLE_EQ(held, 0.104);
  // The window's scatter moves each reading a little: the planner and stage 1 keep the same r.
  const double scatter[] = {0.0003, -0.0002, 0.0004, -0.0001, 0.0002, 0.0003, -0.0003, 0.0001};
  for (const double e : scatter) {
    EXPECT_FALSE(b.observeRadius(radiusReading(0.104 + e, 0.0015))) << e;
    EXPECT_EQ(b.state().radius, held);
    EXPECT_TRUE(b.state().radius_measured);
  }
  EXPECT_EQ(b.state().radius_readings, 9u);
  // Their common errors (calibration, depth, placement) do not average out: no more certain than one.
  EXPECT_DOUBLE_EQ(b.state().radius_sigma, 0.0015);
}

TEST(GraspBelief, TheHeldRadiusFollowsTheMeanOnceItMovesByMoreThanTheHold) {
  GraspBeliefConfig c;
  GraspBelief b(c);
  b.observeRadius(radiusReading(0.104, 0.0015));
  // Readings 1.2 mm longer (within the regrasp's 3 sigma): the mean creeps towards them and the r
  // reported jumps to it once it is more than 0.5 sigma (0.75 mm) from the held one, not before.
  bool moved = false;
  for (int i = 1; i <= 10 && !moved; ++i) {
    moved = b.observeRadius(radiusReading(0.1052, 0.0015));
    const double mean = (0.104 + i * 0.1052) / (i + 1);
    EXPECT_EQ(moved, std::abs(mean - 0.104) > c.radius_hold * 0.0015) << i;
    if (moved) EXPECT_NEAR(b.state().radius, mean, 1e-12);
  }
  EXPECT_TRUE(moved);
  EXPECT_FALSE(b.note().find("grasp moved") != std::string::npos) << b.note();
}

TEST(GraspBelief, ARegraspStartsTheMeanOverFromItsReading) {
  GraspBelief b(GraspBeliefConfig{});
  for (int i = 0; i < 5; ++i) b.observeRadius(radiusReading(0.084 + 0.0001 * i, 0.001));
  EXPECT_EQ(b.state().radius_readings, 5u);
  EXPECT_TRUE(b.observeRadius(radiusReading(0.099, 0.001)));  // 15 mm: far beyond 3 sigma
  EXPECT_EQ(b.state().radius_readings, 1u);
  EXPECT_DOUBLE_EQ(b.state().radius, 0.099);  // not pulled back towards the old place
}

TEST(GripperSettle, EachGoIsARestOfItsOwnEvenWhereTheFingersAre) {
  // A go to the percent the fingers are at squeezes anew (its own finger error): two samples.
  GripperSettleWatch w(0.1, 0.05);
  std::vector<ContactSample> out;
  for (int i = 0; i < 60; ++i) {
    if (i == 30) w.commanded();
    if (auto s = w.add(0.01 * i, 20.0, i < 30 ? 40.0 : 44.0, false)) out.push_back(*s);
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].force, 40.0);
  EXPECT_DOUBLE_EQ(out[1].force, 44.0);  // only the new squeeze's states
}

TEST(FingerContact, TheBelievedFingerErrorSetsSigmaUnlessTheResidualsRefuteIt) {
  // Error-free rests: the residuals are zero, yet d0 is as uncertain as the believed finger error
  // makes it (not zero); rests five times noisier than believed widen it to the residuals'.
  const FingerContactFit exact = fitFingerContact(rests(0.0192, 1e-15, 10, 1), 1.0, 99.0, 0.0001);
  ASSERT_TRUE(exact.valid);
  EXPECT_NEAR(exact.d0, 0.0192, 1e-9);
  EXPECT_DOUBLE_EQ(exact.noise, 0.0001);
  EXPECT_GT(exact.sigma, 0.0001 / std::sqrt(10.0));
  const FingerContactFit noisy = fitFingerContact(rests(0.0192, 0.0005, 10, 1), 1.0, 99.0, 0.0001);
  ASSERT_TRUE(noisy.valid);
  EXPECT_GT(noisy.noise, 0.0003);
  EXPECT_GT(noisy.sigma, 2.0 * exact.sigma);
}

TEST(FingerContact, EarlierGraspsTellThePadsComplianceForANewGraspsD0) {
  // The new grasp has only firm grips (one position): alone they say nothing about c, with the
  // earlier grasp's rests (another d0) they give d0 through its c.
  std::vector<ContactSample> grips;
  for (const ContactSample& s : rests(0.0186, 1e-15, 10, 2))
    if (s.distance == 0.016) grips.push_back(s);
  ASSERT_GE(grips.size(), 2u);
  EXPECT_FALSE(fitFingerContact(grips, 1.0, 99.0, 0.0001).valid);
  const FingerContactFit fit = fitFingerContact(grips, 1.0, 99.0, 0.0001, {rests(0.0192, 1e-15, 10, 3)});
  ASSERT_TRUE(fit.valid) << fit.message;
  EXPECT_NEAR(fit.d0, 0.0186, 1e-9);  // exact rests
  EXPECT_NEAR(fit.compliance, 1.0 / kPercentPerMetre, 1e-12);
  EXPECT_EQ(fit.samples, grips.size());
  EXPECT_EQ(fit.earlier_samples, 10u);
}

TEST(GraspBelief, ReadingsThatClaimNoUncertaintyStillAverageFinitely) {
  GraspBelief b(GraspBeliefConfig{});
  for (int i = 0; i < 5; ++i) b.observeRadius(radiusReading(0.104, 0.0));
  EXPECT_DOUBLE_EQ(b.state().radius, 0.104);
  EXPECT_EQ(b.state().radius_readings, 5u);
  EXPECT_TRUE(std::isfinite(b.state().radius_sigma));
}

TEST(GraspBelief, AFingerErrorTheRestsRefuteIsReportedForTheEstimator) {
  GraspBelief believed(GraspBeliefConfig{});  // finger_sigma 0.1 mm
  believed.addContacts(rests(0.0192, 0.0001, 12, 3));
  EXPECT_EQ(believed.state().finger_sigma, 0.0);  // as believed: nothing to report
  GraspBelief noisy(GraspBeliefConfig{});
  noisy.addContacts(rests(0.0192, 0.0005, 12, 3));
  EXPECT_GT(noisy.state().finger_sigma, 0.0003);
  EXPECT_NE(noisy.state().message.find("finger error"), std::string::npos) << noisy.state().message;
}
