#include "ogr3mot/kalman_bank.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ogr3mot {

namespace {

// Kalman update for a measurement of M state entries (H selects `measured`), without forming H:
// P H^T is a column selection of P, so the update costs O(n^2 M) instead of dense products.
template <int M>
void kalmanUpdate(KalmanState& state, const std::array<int, M>& measured,
                  const Eigen::Matrix<double, M, 1>& innovation,
                  const Eigen::Matrix<double, M, 1>& measurement_variance) {
  Eigen::Matrix<double, kStateDim, M> PHt;
  for (int m = 0; m < M; ++m) PHt.col(m) = state.covariance.col(measured[m]);
  Eigen::Matrix<double, M, M> S;
  for (int m = 0; m < M; ++m) S.row(m) = PHt.row(measured[m]);
  S.diagonal() += measurement_variance;
  const Eigen::Matrix<double, kStateDim, M> K = S.ldlt().solve(PHt.transpose()).transpose();
  state.mean += K * innovation;
  // Coefficient-wise product: Eigen's blocked GEMM path costs more than the work at 11 x 11.
  state.covariance -= K.lazyProduct(PHt.transpose());
  // Keep the covariance exactly symmetric under rounding.
  state.covariance = 0.5 * (state.covariance + state.covariance.transpose()).eval();
  state.mean(kYaw) = wrapAngle(state.mean(kYaw));
}

constexpr std::array<int, kBoxMeasurementDim> kBoxStates = {kX,      kY,     kZ,     kYaw,
                                                            kLength, kWidth, kHeight};
constexpr std::array<int, kBoxMeasurementDim + 2> kBoxAndVelocityStates = {
    kX, kY, kZ, kYaw, kLength, kWidth, kHeight, kVx, kVy};

}  // namespace

Box3D boxOf(const StateVector& mean) {
  Box3D box;
  box.center = mean.segment<3>(kX);
  box.yaw = mean(kYaw);
  box.length = mean(kLength);
  box.width = mean(kWidth);
  box.height = mean(kHeight);
  return box;
}

std::size_t KalmanBank::add(const Detection& detection, const Eigen::Vector3d& initial_velocity) {
  KalmanState state;
  state.object_class = detection.object_class;
  state.mean << detection.box.center, detection.box.yaw, detection.box.length, detection.box.width,
      detection.box.height, initial_velocity, 0.0;
  state.covariance = noiseOf(detection.object_class).initial.asDiagonal();
  states_.push_back(state);
  return states_.size() - 1;
}

void KalmanBank::erase(std::size_t slot) {
  if (slot >= states_.size()) throw std::out_of_range("KalmanBank::erase: no such slot");
  states_[slot] = states_.back();
  states_.pop_back();
}

void KalmanBank::predict(KalmanState& state, double dt, const KalmanClassNoise& noise) {
  // F = I + dt * (rate -> value) for (x, y, z, yaw) <- (vx, vy, vz, yaw_rate): F P F^T is two
  // row/column additions, not two dense 11x11 products.
  constexpr std::array<std::pair<int, int>, 4> kValueRate = {
      {{kX, kVx}, {kY, kVy}, {kZ, kVz}, {kYaw, kYawRate}}};
  StateMatrix& P = state.covariance;
  for (const auto& [value, rate] : kValueRate) {
    state.mean(value) += dt * state.mean(rate);
    P.row(value) += dt * P.row(rate);
  }
  for (const auto& [value, rate] : kValueRate) P.col(value) += dt * P.col(rate);
  state.mean(kYaw) = wrapAngle(state.mean(kYaw));
  P.diagonal() += noise.process_per_second * std::abs(dt);
}

void KalmanBank::predictAll(double dt) {
  for (KalmanState& state : states_) predict(state, dt, noiseOf(state.object_class));
}

void KalmanBank::update(KalmanState& state, const Detection& detection,
                        const KalmanClassNoise& noise, bool correct_yaw_flips,
                        bool measure_velocity) {
  double measured_yaw = detection.box.yaw;
  double yaw_innovation = wrapAngle(measured_yaw - state.mean(kYaw));
  if (correct_yaw_flips && std::abs(yaw_innovation) > M_PI / 2.0) {
    yaw_innovation = wrapAngle(yaw_innovation + M_PI);
  }
  Eigen::Matrix<double, kBoxMeasurementDim, 1> box_innovation;
  box_innovation << detection.box.center - state.mean.segment<3>(kX), yaw_innovation,
      detection.box.length - state.mean(kLength), detection.box.width - state.mean(kWidth),
      detection.box.height - state.mean(kHeight);

  if (measure_velocity && detection.has_velocity) {
    constexpr int M = kBoxMeasurementDim + 2;
    Eigen::Matrix<double, M, 1> innovation;
    innovation << box_innovation, detection.velocity - state.mean.segment<2>(kVx);
    Eigen::Matrix<double, M, 1> variance;
    variance << noise.box_measurement, noise.velocity_measurement;
    kalmanUpdate<M>(state, kBoxAndVelocityStates, innovation, variance);
  } else {
    kalmanUpdate<kBoxMeasurementDim>(state, kBoxStates, box_innovation, noise.box_measurement);
  }
}

void KalmanBank::update(std::size_t slot, const Detection& detection) {
  KalmanState& state = states_.at(slot);
  update(state, detection, noiseOf(state.object_class), config_.correct_yaw_flips,
         config_.measure_velocity);
}

}  // namespace ogr3mot
