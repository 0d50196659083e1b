#include <gtest/gtest.h>

#include <limits>

#include "ogr3mot/detection_validator.h"
#include "ogr3mot/frame_budget.h"

using ogr3mot::Detection;
using ogr3mot::DetectionValidator;
using ogr3mot::RejectionCounter;
using ogr3mot::RejectReason;

namespace {
Detection validCar() {
  Detection detection;
  detection.box.center = {10.0, -2.0, 0.8};
  detection.box.width = 1.9;
  detection.box.length = 4.5;
  detection.box.height = 1.6;
  detection.box.yaw = 0.3;
  detection.score = 0.7;
  return detection;
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(DetectionValidator, AcceptsAValidDetection) {
  EXPECT_FALSE(DetectionValidator().check(validCar()).has_value());
}

TEST(DetectionValidator, RejectsNonFiniteFields) {
  const DetectionValidator validator;
  Detection d = validCar();
  d.box.center.x() = kNaN;
  EXPECT_EQ(validator.check(d), RejectReason::kNonFinite);
  d = validCar();
  d.box.yaw = kInf;
  EXPECT_EQ(validator.check(d), RejectReason::kNonFinite);
  d = validCar();
  d.score = kNaN;
  EXPECT_EQ(validator.check(d), RejectReason::kNonFinite);
}

TEST(DetectionValidator, VelocityIsCheckedOnlyWhenPresent) {
  const DetectionValidator validator;
  Detection d = validCar();
  d.velocity.x() = kNaN;
  d.has_velocity = false;
  EXPECT_FALSE(validator.check(d).has_value());
  d.has_velocity = true;
  EXPECT_EQ(validator.check(d), RejectReason::kNonFinite);
}

TEST(DetectionValidator, RejectsNonPositiveSizes) {
  const DetectionValidator validator;
  Detection d = validCar();
  d.box.height = 0.0;
  EXPECT_EQ(validator.check(d), RejectReason::kNonPositiveSize);
  d = validCar();
  d.box.width = -1.0;
  EXPECT_EQ(validator.check(d), RejectReason::kNonPositiveSize);
}

TEST(DetectionValidator, RejectsScoresOutsideUnitIntervalAndBelowMinimum) {
  Detection d = validCar();
  d.score = 1.5;
  EXPECT_EQ(DetectionValidator().check(d), RejectReason::kScoreOutOfRange);
  d.score = 0.2;
  EXPECT_EQ(DetectionValidator({0.3}).check(d), RejectReason::kBelowMinScore);
  EXPECT_FALSE(DetectionValidator({0.1}).check(d).has_value());
}

TEST(DetectionValidator, FilterRemovesAndCountsKeepingOrder) {
  std::vector<Detection> detections(5, validCar());
  detections[0].score = 0.11;
  detections[1].box.center.y() = kNaN;
  detections[2].score = 0.33;
  detections[3].box.length = 0.0;
  detections[4].score = 0.55;
  RejectionCounter counter;
  counter.add(RejectReason::kUnknownClass);  // earlier counts are kept

  EXPECT_EQ(DetectionValidator().filter(detections, counter), 2u);
  ASSERT_EQ(detections.size(), 3u);
  EXPECT_DOUBLE_EQ(detections[0].score, 0.11);
  EXPECT_DOUBLE_EQ(detections[1].score, 0.33);
  EXPECT_DOUBLE_EQ(detections[2].score, 0.55);
  EXPECT_EQ(counter.count(RejectReason::kNonFinite), 1u);
  EXPECT_EQ(counter.count(RejectReason::kNonPositiveSize), 1u);
  EXPECT_EQ(counter.total(), 3u);
}

TEST(DetectionValidator, EmptyFrameIsFine) {
  std::vector<Detection> none;
  RejectionCounter counter;
  EXPECT_EQ(DetectionValidator().filter(none, counter), 0u);
  EXPECT_EQ(counter.total(), 0u);
}

TEST(FrameBudget, DropsTheLowestScoresOfAClassBeyondItsBudgetAndKeepsTheOrder) {
  std::vector<Detection> detections;
  for (int k = 0; k < 6; ++k) {
    Detection car = validCar();
    car.score = 0.1 * (k + 1);  // 0.1 ... 0.6
    detections.push_back(car);
  }
  Detection person = validCar();
  person.object_class = ogr3mot::ObjectClass::kPedestrian;
  detections.push_back(person);
  RejectionCounter counter;
  ogr3mot::FrameBudget budget(ogr3mot::FrameBudgetConfig{4});
  EXPECT_EQ(budget.apply(detections, counter), 2u);  // the two weakest cars
  ASSERT_EQ(detections.size(), 5u);
  EXPECT_NEAR(detections[0].score, 0.3, 1e-12);  // input order kept
  EXPECT_EQ(detections.back().object_class, ogr3mot::ObjectClass::kPedestrian);
  EXPECT_EQ(counter.count(RejectReason::kOverBudget), 2u);
  EXPECT_EQ(budget.apply(detections, counter), 0u);
}

TEST(FrameBudget, DropsTheLowestScoresOfAllClassesBeyondTheFrameBudget) {
  std::vector<Detection> detections;
  for (int k = 0; k < 6; ++k) {
    Detection d = validCar();
    d.object_class = k % 2 == 0 ? ogr3mot::ObjectClass::kCar : ogr3mot::ObjectClass::kPedestrian;
    d.score = 0.1 * (k + 1);  // 0.1 ... 0.6, classes alternating
    detections.push_back(d);
  }
  RejectionCounter counter;
  ogr3mot::FrameBudget budget(ogr3mot::FrameBudgetConfig{4, 3});
  EXPECT_EQ(budget.apply(detections, counter), 3u);  // both classes lose their weakest
  ASSERT_EQ(detections.size(), 3u);
  EXPECT_NEAR(detections[0].score, 0.4, 1e-12);  // input order kept
  EXPECT_NEAR(detections[2].score, 0.6, 1e-12);
  EXPECT_EQ(counter.count(RejectReason::kOverBudget), 3u);
}
