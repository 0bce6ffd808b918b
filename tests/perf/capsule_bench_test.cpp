// softpair bench --capsules (lib/perf/capsule_bench.hpp): the capsules run in
// the duct's flow by default (re_c), the phases and the share are consistent,
// a bad Re_c is refused. Timings themselves are not asserted.
#include "perf/capsule_bench.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace softpair;

TEST(CapsuleBench, RunsInTheDuctFlowAndReportsItsPhases) {
  perf::CapsuleBenchConfig cfg;
  cfg.box = boundary::ductBox(48, 24, 24);
  cfg.fluid.precision = lattice::Precision::FP32;
  cfg.radius = 4;
  cfg.subdivisions = 2;  // 320 faces
  cfg.threads = 1;
  cfg.steps = 10;
  cfg.half = true;
  EXPECT_EQ(cfg.re_c, 10);  // the duct pairs' Reynolds number unless asked otherwise
  const auto r = perf::runCapsuleBench(cfg);
  EXPECT_EQ(r.steps, 10);
  EXPECT_EQ(r.vertices, 162);
  for (double t : {r.fluid_ms, r.membrane_ms, r.spread_ms, r.interpolate_ms}) EXPECT_GT(t, 0);
  EXPECT_DOUBLE_EQ(r.overhead_fraction, (r.membrane_ms + r.spread_ms + r.interpolate_ms) / r.fluid_ms);
  const std::string json = r.toJson(cfg);
  for (const char* key : {"\"re_c\": 10", "\"half\": true", "\"fluid_ms\"", "\"overhead_fraction\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  cfg.re_c = -1;
  EXPECT_THROW(perf::runCapsuleBench(cfg), std::invalid_argument);
}
