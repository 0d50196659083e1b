#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "ogr3mot/detection.h"
#include "ogr3mot/object_class.h"

namespace ogr3mot {

inline constexpr int kStateDim = 11;          // x y z yaw l w h vx vy vz yaw_rate
inline constexpr int kBoxMeasurementDim = 7;  // x y z yaw l w h
using StateVector = Eigen::Matrix<double, kStateDim, 1>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;

// Indices into StateVector.
enum StateIndex : int {
  kX = 0,
  kY,
  kZ,
  kYaw,
  kLength,
  kWidth,
  kHeight,
  kVx,
  kVy,
  kVz,
  kYawRate,
};

// Noise of one class, all as diagonal variances. Process noise is per second of prediction (the
// covariance grows by process_per_second * dt), so the same numbers serve 2, 10 and 20 Hz.
struct KalmanClassNoise {
  StateVector initial = StateVector::Constant(1.0);
  StateVector process_per_second = StateVector::Constant(0.1);
  Eigen::Matrix<double, kBoxMeasurementDim, 1> box_measurement =
      Eigen::Matrix<double, kBoxMeasurementDim, 1>::Constant(0.1);
  Eigen::Vector2d velocity_measurement = Eigen::Vector2d::Constant(0.5);
};

struct KalmanConfig {
  std::array<KalmanClassNoise, kNumObjectClasses> noise{};
  // Detectors often report the heading flipped by pi; a measurement more than pi/2 away from the
  // predicted yaw is turned around before the update (as AB3DMOT does).
  bool correct_yaw_flips = true;
  // The detector's velocity is used as a measurement when it has one.
  bool measure_velocity = true;
};

struct KalmanState {
  StateVector mean = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Identity();
  ObjectClass object_class = ObjectClass::kCar;
};

// One 11-state constant-velocity Kalman filter per track, stored contiguously so that the predict
// step of a frame runs over all tracks in one loop. Slots are dense: erase() moves the last filter
// into the freed slot, and the owner mirrors that on its own per-track records.
class KalmanBank {
 public:
  explicit KalmanBank(KalmanConfig config = {}) : config_(std::move(config)) {}

  // A new filter at the detection's box with the given initial velocity; returns its slot.
  std::size_t add(const Detection& detection, const Eigen::Vector3d& initial_velocity);
  void erase(std::size_t slot);
  void clear() { states_.clear(); }

  void predictAll(double dt);
  void update(std::size_t slot, const Detection& detection);

  const KalmanState& state(std::size_t slot) const { return states_.at(slot); }
  std::size_t size() const { return states_.size(); }
  const KalmanConfig& config() const { return config_; }

  // The filter equations on a single state, exposed for tests and for the offline track
  // generation of training data.
  static void predict(KalmanState& state, double dt, const KalmanClassNoise& noise);
  static void update(KalmanState& state, const Detection& detection, const KalmanClassNoise& noise,
                     bool correct_yaw_flips, bool measure_velocity);

 private:
  const KalmanClassNoise& noiseOf(ObjectClass object_class) const {
    return config_.noise[classIndex(object_class)];
  }

  KalmanConfig config_;
  std::vector<KalmanState> states_;
};

// The box part of a state.
Box3D boxOf(const StateVector& mean);

}  // namespace ogr3mot
