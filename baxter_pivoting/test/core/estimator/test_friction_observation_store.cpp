// Unit tests for the observations file: exact round trip, malformed files rejected with the line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "baxter_pivoting/estimator/friction_observation_store.h"

using namespace baxter_pivoting;

namespace {
std::string tempPath(const char* name) { return ::testing::TempDir() + name; }

FrictionObservation goodObservation() {
  FrictionObservation o;
  o.initial_velocity = 21.0;
  o.finger_distance = 0.0171;
  o.observed_angle = 0.55;
  return o;
}
}  // namespace

TEST(FrictionObservationStore, RoundTripsExactly) {
  StoredFriction data;
  data.prior_mu = 0.1;
  data.prior_xi = 1.0 / 3.0;
  auto o = goodObservation();
  o.start_angle = 0.1234567890123;
  o.gravity = {-1.7, 0.25};
  o.weight = 2.5;
  o.stop_deceleration = 1234.5;
  o.stop_turn_share = 0.2681234567;
  o.stop_along_share = -0.8091234567;
  o.ramp_acceleration = 78.91234567;
  o.grip_distance = 0.0160001234;
  o.release_angle = 0.1134567890123;
  o.grasp_radius = 0.10412345678;
  o.grasp_d0 = 0.01923456789;
  data.observations = {goodObservation(), o};
  const std::string path = tempPath("friction_roundtrip.yaml");
  saveFrictionObservations(path, data);
  const auto back = loadFrictionObservations(path);
  EXPECT_EQ(back.prior_mu, data.prior_mu);
  EXPECT_EQ(back.prior_xi, data.prior_xi);
  ASSERT_EQ(back.observations.size(), 2u);
  EXPECT_EQ(back.observations[1].start_angle, o.start_angle);
  EXPECT_EQ(back.observations[1].gravity.g_p, -1.7);
  EXPECT_EQ(back.observations[1].gravity.direction, 0.25);
  EXPECT_EQ(back.observations[1].observed_angle, o.observed_angle);
  EXPECT_EQ(back.observations[1].weight, 2.5);
  EXPECT_EQ(back.observations[1].stop_deceleration, 1234.5);
  EXPECT_EQ(back.observations[1].stop_turn_share, o.stop_turn_share);
  EXPECT_EQ(back.observations[1].stop_along_share, o.stop_along_share);
  EXPECT_EQ(back.observations[0].stop_along_share, 0.0);
  EXPECT_EQ(back.observations[1].ramp_acceleration, o.ramp_acceleration);
  EXPECT_EQ(back.observations[1].grip_distance, o.grip_distance);
  EXPECT_EQ(back.observations[0].ramp_acceleration, 0.0);
  EXPECT_EQ(back.observations[1].release_angle, o.release_angle);
  EXPECT_EQ(back.observations[1].grasp_radius, o.grasp_radius);
  EXPECT_EQ(back.observations[1].grasp_d0, o.grasp_d0);
  EXPECT_EQ(back.observations[0].grasp_radius, 0.0) << "no grasp stays the configured tool's";
  EXPECT_TRUE(std::isnan(back.observations[0].release_angle)) << "not measured stays not measured";
  data.observations.clear();
  saveFrictionObservations(path, data);
  EXPECT_TRUE(loadFrictionObservations(path).observations.empty());
  std::remove(path.c_str());
}

TEST(FrictionObservationStore, MalformedFilesNameTheLine) {
  const std::string path = tempPath("friction_bad.yaml");
  {
    std::ofstream out(path);
    out << "prior: {mu: 0.1, xi: 1}\nobservations:\n  - {start_angle: zero, initial_velocity: 21}\n";
  }
  try {
    loadFrictionObservations(path);
    ADD_FAILURE() << "accepted a malformed file";
  } catch (const ObservationStoreError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "observations: []\n";
  }
  EXPECT_THROW(loadFrictionObservations(path), ObservationStoreError);
  std::remove(path.c_str());
  EXPECT_THROW(loadFrictionObservations(path), ObservationStoreError);
  EXPECT_THROW(saveFrictionObservations("/nonexistent-dir/x.yaml", StoredFriction{}), ObservationStoreError);
}

TEST(FrictionObservationStore, AFileWithAnAbsurdObservationIsRefusedNamingItsLine) {
  const std::string path = tempPath("friction_absurd.yaml");
  {
    std::ofstream out(path);
    out << "# comment\nprior: {mu: 0.1, xi: 1}\nobservations:\n"
           "  - {start_angle: 0, initial_velocity: 21, finger_distance: 0.0171, gravity: 0, gravity_direction: 0, "
           "observed_angle: 0.55, weight: 1}\n"
           "  - {start_angle: 0, initial_velocity: 1000000, finger_distance: 0.0171, gravity: 0, gravity_direction: 0, "
           "observed_angle: 0.55, weight: 1}\n";
  }
  const StoredFriction data = loadFrictionObservations(path);
  ASSERT_EQ(data.lines, (std::vector<int>{4, 5}));
  FrictionEstimatorConfig c;
  c.limits.max_initial_velocity = 22.5;
  const FrictionEstimator estimator(c);
  try {
    checkStoredObservations(path, data, estimator);
    ADD_FAILURE() << "accepted a file with a 1e6 rad/s observation";
  } catch (const ObservationStoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":5: observation refused: initial velocity"), std::string::npos)
        << e.what();
  }
  // Without that line the same file passes.
  StoredFriction good = data;
  good.observations.pop_back();
  EXPECT_NO_THROW(checkStoredObservations(path, good, estimator));
  std::remove(path.c_str());
}
