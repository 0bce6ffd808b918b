#include "analysis/curve.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

using namespace softpair::analysis;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Curve, ReadsCommentedCsvAndInterpolatesLinearly) {
  const Curve c = readCurveCsv(writeTemp("c.csv", "# header\n0, 1\n2, 5\n# mid comment\n4, 1\n"));
  ASSERT_EQ(c.x.size(), 3u);
  EXPECT_DOUBLE_EQ(interpolate(c, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(interpolate(c, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(interpolate(c, 4.0), 1.0);
  EXPECT_THROW(interpolate(c, 4.5), std::out_of_range);
}

TEST(Curve, RefusesMalformedRowsAndUnorderedX) {
  EXPECT_THROW(readCurveCsv(writeTemp("bad1.csv", "0, 1\nfoo\n")), std::runtime_error);
  EXPECT_THROW(readCurveCsv(writeTemp("bad2.csv", "0, 1\n0, 2\n")), std::runtime_error);
  EXPECT_THROW(readCurveCsv(writeTemp("bad3.csv", "# nothing\n")), std::runtime_error);
  EXPECT_THROW(readCurveCsv("/nonexistent/curve.csv"), std::runtime_error);
}

// A model offset by a constant from the reference has that constant as its RMS
// difference; points past x_max or outside the model are ignored.
TEST(Curve, RmsDifferenceOfAnOffsetIsTheOffset) {
  Curve model{{0, 1, 2, 3}, {0.5, 1.5, 2.5, 3.5}};
  Curve ref{{0.5, 1.5, 2.5, 10}, {0.5, 1.5, 2.5, 99}};
  EXPECT_NEAR(rmsDifference(model, ref, 3.0), 0.5, 1e-15);
  EXPECT_NEAR(rmsDifference(model, ref, 1.0), 0.5, 1e-15);
  EXPECT_THROW(rmsDifference(model, ref, 0.1), std::invalid_argument);
}
