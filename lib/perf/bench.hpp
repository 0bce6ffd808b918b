#pragma once
// The project's own benchmark (softpair bench): the fused fluid step, timed in
// the same run as the machine's streaming bandwidth, so that a result is a
// fraction of the measured roofline rather than a bare MLUPS figure.
#include <string>
#include <vector>

#include "boundary/box.hpp"
#include "lattice/fluid.hpp"

namespace softpair::perf {

struct BenchConfig {
  boundary::Box box = boundary::periodicBox(128, 128, 128);
  lattice::FluidParams fluid;  // a uniform body force by default (see cli)
  int threads = 2;
  int repetitions = 5;
  long steps = 0;  // per repetition; 0 = choose ~1.5e8 node updates, even
};

struct BenchResult {
  long nodes = 0, steps = 0;
  int threads = 0;
  std::vector<double> mlups;  // one per repetition
  double mlups_median = 0, mlups_best = 0;
  double bandwidth_gbs = 0, bandwidth_best_gbs = 0;  // triad, median and best
  double bytes_per_update = 0;
  double roofline_mlups = 0;      // bandwidth / bytes per update
  double roofline_fraction = 0;   // median over repetitions of (MLUPS x bytes) / triad bandwidth measured right after
  // The same against the in-place update stream (the AA kernel's own access
  // pattern: every line read and written back), measured right after as well.
  double bandwidth_update_gbs = 0, roofline_fraction_update = 0;
  // Breakdown over all timed repetitions: each sweep alone as MLUPS, and the
  // halo passes' share of the step time.
  double even_sweep_mlups = 0, odd_sweep_mlups = 0, halo_fraction = 0;
  std::string toJson(const BenchConfig& cfg) const;
};

BenchResult runBench(const BenchConfig& cfg);

}  // namespace softpair::perf
