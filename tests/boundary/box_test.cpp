// Unit tests of the box description (lib/boundary/box.hpp).
#include "boundary/box.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace softpair::boundary;

TEST(Box, RejectsEmptyAndNegativeSizes) {
  EXPECT_THROW(periodicBox(0, 4, 4).validate(), std::invalid_argument);
  EXPECT_THROW(periodicBox(4, -3, 4).validate(), std::invalid_argument);
  EXPECT_NO_THROW(periodicBox(1, 1, 1).validate());
}

TEST(Box, RejectsWallVelocityNormalToWall) {
  Box b = ductBox(8, 8, 8);
  b.axes[2].high_wall_velocity = {0.01, 0, 0};
  EXPECT_NO_THROW(b.validate());
  b.axes[2].high_wall_velocity = {0, 0, 0.01};
  EXPECT_THROW(b.validate(), std::invalid_argument);
}

TEST(Box, ErrorNamesTheAxis) {
  try {
    periodicBox(4, 4, 0).validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("along z"), std::string::npos) << e.what();
  }
}
