#include "compiler/front/units.h"

#include <gtest/gtest.h>

#include "weldc/runtime/frame.h"

namespace weldc {
namespace {

TEST(Units, LengthsConvertExactly) {
  EXPECT_EQ(to_canonical(12.5, *find_unit("mm")), 12.5);
  EXPECT_EQ(to_canonical(1.2, *find_unit("m")), 1200);
  EXPECT_EQ(to_canonical(35, *find_unit("cm")), 350);
}

TEST(Units, DegreesAsTheRuntimeConvertsThem) {
  // The same arithmetic as deg(), so that a robot file gives bit-identical parameters.
  for (double d : {-90.494, 0.482, 349.515, -18.0, 0.279}) {
    EXPECT_EQ(to_canonical(d, *find_unit("deg")), deg(d)) << d;
  }
}

TEST(Units, SpeedsAndTimes) {
  EXPECT_DOUBLE_EQ(to_canonical(30, *find_unit("cm/min")), 5.0);  // mm/s
  EXPECT_DOUBLE_EQ(to_canonical(6, *find_unit("m/min")), 100.0);
  EXPECT_EQ(to_canonical(250, *find_unit("ms")), 0.25);
  EXPECT_EQ(to_canonical(20, *find_unit("%")), 0.2);
  EXPECT_EQ(to_canonical(15, *find_unit("L/min")), 250000.0);  // mm^3/s
}

TEST(Units, RoundTrip) {
  for (const Unit& u : all_units()) {
    EXPECT_NEAR(from_canonical(to_canonical(37.25, u), u), 37.25, 1e-12) << u.name;
  }
}

TEST(Units, DimensionsMultiplyAndDivide) {
  const Dimension length = find_unit("mm")->dimension;
  const Dimension time = find_unit("s")->dimension;
  EXPECT_EQ(length / time, find_unit("mm/s")->dimension);
  EXPECT_EQ(find_unit("Hz")->dimension * time, Dimension::none());
  EXPECT_EQ(dimension_name(length / time), "speed");
  EXPECT_EQ(dimension_name(find_unit("deg/s")->dimension), "angular speed");
  EXPECT_EQ(dimension_name(length * length), "quantity in mm^2");
  EXPECT_EQ(dimension_name(Dimension::none()), "number");
  EXPECT_EQ(canonical_unit(length / (time * time)), "mm/s^2");
}

TEST(Units, UnknownUnitsAreNotGuessed) {
  EXPECT_FALSE(find_unit("mmm"));
  EXPECT_FALSE(find_unit("Deg"));
  EXPECT_FALSE(find_unit("km"));
}

}  // namespace
}  // namespace weldc
