// Kalman bank (Sec. 3.1 "Track nodes": 11 states, constant velocity), against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "ogr3mot/kalman_bank.h"
#include "test_helpers.h"

using namespace ogr3mot;

namespace {
KalmanClassNoise unitNoise() {
  KalmanClassNoise noise;
  noise.initial = StateVector::Constant(1.0);
  noise.process_per_second = StateVector::Constant(0.5);
  noise.box_measurement.setConstant(1.0);
  noise.velocity_measurement.setConstant(1.0);
  return noise;
}
}  // namespace

TEST(KalmanBank, PredictMovesWithConstantVelocityAndGrowsCovariance) {
  KalmanState state;
  state.mean << 1, 2, 0.5, 0.1, 4, 2, 1.5, 3, -1, 0.2, 0.4;
  state.covariance = StateMatrix::Identity();
  KalmanBank::predict(state, 0.5, unitNoise());
  EXPECT_DOUBLE_EQ(state.mean(kX), 1 + 3 * 0.5);
  EXPECT_DOUBLE_EQ(state.mean(kY), 2 - 1 * 0.5);
  EXPECT_DOUBLE_EQ(state.mean(kZ), 0.5 + 0.2 * 0.5);
  EXPECT_DOUBLE_EQ(state.mean(kYaw), 0.1 + 0.4 * 0.5);
  EXPECT_DOUBLE_EQ(state.mean(kLength), 4);
  // P' = F P F^T + Q dt with P = I: var(x) = 1 + dt^2 + 0.5 dt, cov(x, vx) = dt.
  EXPECT_DOUBLE_EQ(state.covariance(kX, kX), 1 + 0.25 + 0.25);
  EXPECT_DOUBLE_EQ(state.covariance(kX, kVx), 0.5);
  EXPECT_DOUBLE_EQ(state.covariance(kVx, kVx), 1 + 0.25);
  EXPECT_DOUBLE_EQ(state.covariance(kLength, kLength), 1 + 0.25);
}

TEST(KalmanBank, PredictWrapsYaw) {
  KalmanState state;
  state.mean(kYaw) = 3.0;
  state.mean(kYawRate) = 1.0;
  KalmanBank::predict(state, 0.5, unitNoise());
  EXPECT_NEAR(state.mean(kYaw), 3.5 - 2 * M_PI, 1e-12);
}

TEST(KalmanBank, UpdateMatchesHandComputedScalarGain) {
  // P = I, R = I, H selects the box: the gain on each box state is P/(P+R) = 1/2 and the
  // unmeasured velocity does not move (no correlation yet).
  KalmanState state;
  state.mean << 0, 0, 0, 0, 4, 2, 1.5, 1, 0, 0, 0;
  Detection detection = test::makeDetection(2.0, -1.0);
  detection.box.center.z() = 1.0;
  detection.box.yaw = 0.2;
  KalmanBank::update(state, detection, unitNoise(), true, true);
  EXPECT_NEAR(state.mean(kX), 1.0, 1e-12);
  EXPECT_NEAR(state.mean(kY), -0.5, 1e-12);
  EXPECT_NEAR(state.mean(kZ), 0.5, 1e-12);
  EXPECT_NEAR(state.mean(kYaw), 0.1, 1e-12);
  EXPECT_NEAR(state.mean(kVx), 1.0, 1e-12);
  EXPECT_NEAR(state.covariance(kX, kX), 0.5, 1e-12);
  EXPECT_NEAR(state.covariance(kVx, kVx), 1.0, 1e-12);
}

TEST(KalmanBank, UpdateUsesCorrelationAfterPredict) {
  // After one predict with dt = 1 and no process noise, cov(x, vx) = 1 and var(x) = 2: a position
  // innovation of 3 moves x by 3 * 2/3 = 2 and vx by 3 * 1/3 = 1.
  KalmanClassNoise noise = unitNoise();
  noise.process_per_second.setZero();
  KalmanState state;
  state.mean << 0, 0, 0, 0, 4, 2, 1.5, 0, 0, 0, 0;
  KalmanBank::predict(state, 1.0, noise);
  Detection detection = test::makeDetection(3.0, 0.0);
  detection.box.center.z() = 0.0;
  KalmanBank::update(state, detection, noise, true, false);
  EXPECT_NEAR(state.mean(kX), 2.0, 1e-12);
  EXPECT_NEAR(state.mean(kVx), 1.0, 1e-12);
}

TEST(KalmanBank, YawInnovationWrapsAroundPi) {
  // Predicted 3.1 rad, measured -3.1 rad: the innovation is +0.083 rad, not -6.2.
  KalmanState state;
  state.mean << 0, 0, 0, 3.1, 4, 2, 1.5, 0, 0, 0, 0;
  Detection detection = test::makeDetection(0.0, 0.0);
  detection.box.center.z() = 0.0;
  detection.box.yaw = -3.1;
  KalmanBank::update(state, detection, unitNoise(), false, false);
  const double innovation = 2 * M_PI - 6.2;
  EXPECT_NEAR(state.mean(kYaw), wrapAngle(3.1 + innovation / 2), 1e-12);
  EXPECT_GT(std::abs(state.mean(kYaw)), 3.1);
}

TEST(KalmanBank, FlippedHeadingIsTurnedAroundWhenEnabled) {
  KalmanState state;
  state.mean << 0, 0, 0, 0.0, 4, 2, 1.5, 0, 0, 0, 0;
  Detection detection = test::makeDetection(0.0, 0.0);
  detection.box.center.z() = 0.0;
  detection.box.yaw = M_PI - 0.2;  // the same box seen backwards, i.e. -0.2
  KalmanState corrected = state;
  KalmanBank::update(corrected, detection, unitNoise(), true, false);
  EXPECT_NEAR(corrected.mean(kYaw), -0.1, 1e-12);
  KalmanBank::update(state, detection, unitNoise(), false, false);
  EXPECT_NEAR(state.mean(kYaw), (M_PI - 0.2) / 2, 1e-12);
}

TEST(KalmanBank, DetectorVelocityIsMeasuredWhenPresent) {
  KalmanState state;
  state.mean << 0, 0, 0, 0, 4, 2, 1.5, 0, 0, 0, 0;
  Detection detection = test::makeDetection(0.0, 0.0);
  detection.box.center.z() = 0.0;
  detection.has_velocity = true;
  detection.velocity = {4.0, -2.0};
  KalmanBank::update(state, detection, unitNoise(), true, true);
  EXPECT_DOUBLE_EQ(state.mean(kVx), 2.0);
  EXPECT_DOUBLE_EQ(state.mean(kVy), -1.0);
  KalmanState ignored;
  ignored.mean = StateVector::Zero();
  KalmanBank::update(ignored, detection, unitNoise(), true, false);
  EXPECT_DOUBLE_EQ(ignored.mean(kVx), 0.0);
}

TEST(KalmanBank, BankPredictsAllAndErasesBySwappingTheLast) {
  KalmanConfig config;
  for (auto& noise : config.noise) noise = unitNoise();
  KalmanBank bank(config);
  bank.add(test::makeDetection(0, 0), {1, 0, 0});
  bank.add(test::makeDetection(10, 0, ObjectClass::kPedestrian), {0, 1, 0});
  bank.add(test::makeDetection(20, 0), {0, 0, 0});
  bank.predictAll(2.0);
  EXPECT_DOUBLE_EQ(bank.state(0).mean(kX), 2.0);
  EXPECT_DOUBLE_EQ(bank.state(1).mean(kY), 2.0);
  EXPECT_EQ(bank.state(1).object_class, ObjectClass::kPedestrian);
  bank.erase(0);
  ASSERT_EQ(bank.size(), 2u);
  EXPECT_DOUBLE_EQ(bank.state(0).mean(kX), 20.0);
  EXPECT_THROW(bank.erase(5), std::out_of_range);
}
