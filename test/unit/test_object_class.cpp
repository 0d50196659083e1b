#include <gtest/gtest.h>

#include "ogr3mot/object_class.h"

using ogr3mot::ObjectClass;

TEST(ObjectClass, NamesRoundTripForAllSevenTrackingClasses) {
  for (const ObjectClass object_class : ogr3mot::kAllObjectClasses) {
    EXPECT_EQ(ogr3mot::classFromName(ogr3mot::className(object_class)), object_class);
  }
  EXPECT_EQ(ogr3mot::className(ObjectClass::kPedestrian), "pedestrian");
  EXPECT_EQ(ogr3mot::classIndex(ObjectClass::kTruck), 6u);
}

TEST(ObjectClass, UnknownNamesAreRejected) {
  EXPECT_FALSE(ogr3mot::classFromName("Car").has_value());  // names are case-sensitive
  EXPECT_FALSE(ogr3mot::classFromName("construction_vehicle").has_value());
  EXPECT_FALSE(ogr3mot::classFromName("").has_value());
}

TEST(ObjectClass, KittiTypesMapToNuScenesClasses) {
  EXPECT_EQ(ogr3mot::classFromKittiType("Car"), ObjectClass::kCar);
  EXPECT_EQ(ogr3mot::classFromKittiType("Pedestrian"), ObjectClass::kPedestrian);
  EXPECT_EQ(ogr3mot::classFromKittiType("Cyclist"), ObjectClass::kBicycle);
  for (const char* untracked : {"Van", "Truck", "Tram", "Misc", "Person", "DontCare"}) {
    EXPECT_FALSE(ogr3mot::classFromKittiType(untracked).has_value()) << untracked;
  }
}
