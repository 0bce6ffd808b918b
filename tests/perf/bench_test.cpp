// softpair bench's result (lib/perf/bench.hpp): the fields the closing notes
// and data/bench/ rely on are present and consistent. Timings themselves are
// not asserted (a shared machine's speed is no test).
#include "perf/bench.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace softpair;

TEST(Bench, ReportsSweepsHaloAndRoofline) {
  perf::BenchConfig cfg;
  cfg.box = boundary::periodicBox(24, 12, 10);
  cfg.fluid.body_force = {1e-6, 0, 0};
  cfg.threads = 1;
  cfg.repetitions = 2;
  cfg.steps = 6;
  const auto r = perf::runBench(cfg);
  EXPECT_EQ(r.steps, 6);
  EXPECT_EQ(r.mlups.size(), 2u);
  EXPECT_GT(r.mlups_median, 0);
  EXPECT_GT(r.even_sweep_mlups, 0);
  EXPECT_GT(r.odd_sweep_mlups, 0);
  EXPECT_GE(r.halo_fraction, 0);
  EXPECT_LT(r.halo_fraction, 1);
  EXPECT_EQ(r.bytes_per_update, 304);  // FP64 in-place D3Q19, uniform force: no field read
  const std::string json = r.toJson(cfg);
  for (const char* key : {"\"mlups\"", "\"bandwidth_gbs\"", "\"bytes_per_update\"", "\"roofline_fraction\"",
                          "\"even_sweep_mlups\"", "\"odd_sweep_mlups\"", "\"halo_fraction\"", "\"git_commit\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST(Bench, PhaseSecondsSplitByParity) {
  lattice::FluidParams p;
  auto f = lattice::Fluid::create(boundary::periodicBox(8, 8, 8), p);
  f->run(3);  // two even steps, one odd
  const auto t = f->phaseSeconds();
  EXPECT_GT(t.even_sweep, 0);
  EXPECT_GT(t.odd_sweep, 0);
  EXPECT_GT(t.halo, 0);
}
