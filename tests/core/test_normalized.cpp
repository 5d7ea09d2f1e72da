// normalized(): unit vectors, and the fallback for a vector without a length.
#include <meshtex/core.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace meshtex {
namespace {

TEST(Normalized, ScalesToUnitLength) {
    const Vec3 n = normalized({3, 0, -4});
    EXPECT_DOUBLE_EQ(n.x, 0.6);
    EXPECT_DOUBLE_EQ(n.z, -0.8);
    EXPECT_DOUBLE_EQ(length(normalized({1e-150, 2e-150, 3e-150})), 1);
    EXPECT_DOUBLE_EQ(length(normalized({1e150, -2e150, 3e150})), 1);
}

TEST(Normalized, ZeroLengthGivesTheFallback) {
    EXPECT_EQ(normalized({}), Vec3{});
    EXPECT_EQ(normalized({}, {0, 0, 1}), (Vec3{0, 0, 1}));
    // Its squared length underflows: no length to divide by.
    const Vec3 tiny{1e-170, 0, 0};
    EXPECT_EQ(normalized(tiny), Vec3{});
    EXPECT_EQ(normalized(tiny, tiny), tiny);
}

TEST(Normalized, NanGivesTheFallback) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(normalized({nan, 1, 0}), Vec3{});
    EXPECT_EQ(normalized({nan, 1, 0}, {1, 0, 0}), (Vec3{1, 0, 0}));
}

TEST(Normalized, OverflowIsNotCaught) {
    // As documented: the finite components of a vector whose squared length
    // overflows come out 0, infinite ones NaN.
    EXPECT_EQ(normalized({1e200, 0, 0}, {0, 0, 1}), Vec3{});
    const Vec3 n = normalized({HUGE_VAL, 1, 0});
    EXPECT_TRUE(std::isnan(n.x));
    EXPECT_EQ(n.y, 0);
}

}  // namespace
}  // namespace meshtex
