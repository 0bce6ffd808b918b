// Unit tests of the bandwidth probe (lib/perf/bandwidth.hpp): the triad must
// compute the right thing, or the bytes it claims to move are not moved.
#include "perf/bandwidth.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace softpair::perf;

TEST(Bandwidth, TriadComputesEveryElement) {
  for (std::size_t n : {1ul, 7ul, 64ul, 1001ul}) {
    std::vector<double> a(n + 3, -1), b(n + 3), c(n + 3);
    for (std::size_t i = 0; i < n + 3; ++i) { b[i] = i; c[i] = 2.0 * i; }
    triad(a.data() + 1, b.data() + 1, c.data() + 1, 0.5, n);  // deliberately misaligned
    EXPECT_EQ(a[0], -1);
    for (std::size_t i = 1; i <= n; ++i) EXPECT_EQ(a[i], b[i] + 0.5 * c[i]);
    EXPECT_EQ(a[n + 1], -1);
  }
}

TEST(Bandwidth, UpdateInPlaceComputesEveryElement) {
  for (std::size_t n : {1ul, 7ul, 1001ul}) {
    std::vector<double> a(n + 2, -1);
    for (std::size_t i = 1; i <= n; ++i) a[i] = double(i);
    updateInPlace(a.data() + 1, 0.5, 2.0, n);
    EXPECT_EQ(a[0], -1);
    for (std::size_t i = 1; i <= n; ++i) EXPECT_EQ(a[i], 0.5 * double(i) + 2.0);
    EXPECT_EQ(a[n + 1], -1);
  }
  TriadProbe probe(8 << 20);
  EXPECT_GT(probe.measureUpdateGBs(), 0.1);
}

TEST(Bandwidth, MedianOfOddAndEven) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
}

TEST(Bandwidth, MeasuresAPositiveRate) {
  const auto r = triadBandwidth(8 << 20, 3);
  EXPECT_GT(r.median_gbs, 0.1);
  EXPECT_GE(r.best_gbs, r.median_gbs);
}
