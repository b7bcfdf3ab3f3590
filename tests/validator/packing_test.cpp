#include <gtest/gtest.h>

#include "validator/rules.h"

namespace shadecheck::validator {
namespace {

TEST(Packing, FourColumnEntriesTakeWholeRows) {
  EXPECT_TRUE(fits_packing({{8, 4}}, 8));
  EXPECT_FALSE(fits_packing({{8, 4}, {1, 1}}, 8));
}

TEST(Packing, FloatsFillTheFourthColumnOfVec3Rows) {
  EXPECT_TRUE(fits_packing({{4, 4}, {4, 3}, {4, 1}}, 8));
  EXPECT_FALSE(fits_packing({{4, 4}, {4, 3}, {5, 1}}, 8));
}

TEST(Packing, Vec2sPairUp) {
  EXPECT_TRUE(fits_packing({{8, 2}, {8, 2}}, 8));
  EXPECT_FALSE(fits_packing({{8, 2}, {8, 2}, {1, 2}}, 8));
  EXPECT_TRUE(fits_packing({{7, 4}, {1, 2}, {1, 1}, {1, 1}}, 8));  // a vec2 and two floats
}

// An array takes consecutive rows of the same columns: it cannot be split to fit.
TEST(Packing, ArraysStayInTheirColumns) {
  EXPECT_TRUE(fits_packing({{8, 2}}, 8));
  EXPECT_FALSE(fits_packing({{9, 2}}, 8));
  EXPECT_TRUE(fits_packing({{8, 1}, {8, 1}, {8, 1}, {8, 1}}, 8));
  EXPECT_FALSE(fits_packing({{9, 1}}, 8));
  EXPECT_FALSE(fits_packing({{8, 1}, {8, 1}, {8, 1}, {8, 1}, {1, 1}}, 8));
}

TEST(Packing, MatricesCountTheirColumns) {
  EXPECT_TRUE(fits_packing({{4, 4}, {4, 4}}, 8));  // two mat4
  EXPECT_FALSE(fits_packing({{4, 4}, {4, 4}, {3, 3}}, 8));
}

}  // namespace
}  // namespace shadecheck::validator
