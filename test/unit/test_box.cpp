#include <gtest/gtest.h>

#include <cmath>

#include "ogr3mot/box.h"

TEST(WrapAngle, MapsIntoHalfOpenPiInterval) {
  EXPECT_NEAR(ogr3mot::wrapAngle(0.25), 0.25, 1e-12);
  EXPECT_NEAR(ogr3mot::wrapAngle(2.0 * M_PI + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(ogr3mot::wrapAngle(-2.0 * M_PI - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(ogr3mot::wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(ogr3mot::wrapAngle(M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(ogr3mot::wrapAngle(-M_PI), -M_PI, 1e-12);
}
