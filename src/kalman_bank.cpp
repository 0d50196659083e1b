#include "ogr3mot/kalman_bank.h"

#include <cmath>
#include <stdexcept>

namespace ogr3mot {

namespace {

template <int M>
void kalmanUpdate(KalmanState& state, const Eigen::Matrix<double, M, kStateDim>& H,
                  const Eigen::Matrix<double, M, 1>& innovation,
                  const Eigen::Matrix<double, M, 1>& measurement_variance) {
  const Eigen::Matrix<double, M, M> S =
      H * state.covariance * H.transpose() +
      Eigen::Matrix<double, M, M>(measurement_variance.asDiagonal());
  const Eigen::Matrix<double, kStateDim, M> K =
      state.covariance * H.transpose() * S.ldlt().solve(Eigen::Matrix<double, M, M>::Identity());
  state.mean += K * innovation;
  // Joseph form keeps the covariance symmetric positive definite under rounding.
  const StateMatrix I_KH = StateMatrix::Identity() - K * H;
  state.covariance = I_KH * state.covariance * I_KH.transpose() +
                     K * Eigen::Matrix<double, M, M>(measurement_variance.asDiagonal()) *
                         K.transpose();
  state.mean(kYaw) = wrapAngle(state.mean(kYaw));
}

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
  StateMatrix F = StateMatrix::Identity();
  F(kX, kVx) = dt;
  F(kY, kVy) = dt;
  F(kZ, kVz) = dt;
  F(kYaw, kYawRate) = dt;
  state.mean = F * state.mean;
  state.mean(kYaw) = wrapAngle(state.mean(kYaw));
  state.covariance = F * state.covariance * F.transpose();
  state.covariance.diagonal() += noise.process_per_second * std::abs(dt);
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
    Eigen::Matrix<double, M, kStateDim> H = Eigen::Matrix<double, M, kStateDim>::Zero();
    H.topLeftCorner<kBoxMeasurementDim, kBoxMeasurementDim>().setIdentity();
    H(7, kVx) = 1.0;
    H(8, kVy) = 1.0;
    Eigen::Matrix<double, M, 1> innovation;
    innovation << box_innovation, detection.velocity - state.mean.segment<2>(kVx);
    Eigen::Matrix<double, M, 1> variance;
    variance << noise.box_measurement, noise.velocity_measurement;
    kalmanUpdate<M>(state, H, innovation, variance);
  } else {
    Eigen::Matrix<double, kBoxMeasurementDim, kStateDim> H =
        Eigen::Matrix<double, kBoxMeasurementDim, kStateDim>::Zero();
    H.leftCols<kBoxMeasurementDim>().setIdentity();
    kalmanUpdate<kBoxMeasurementDim>(state, H, box_innovation, noise.box_measurement);
  }
}

void KalmanBank::update(std::size_t slot, const Detection& detection) {
  KalmanState& state = states_.at(slot);
  update(state, detection, noiseOf(state.object_class), config_.correct_yaw_flips,
         config_.measure_velocity);
}

}  // namespace ogr3mot
