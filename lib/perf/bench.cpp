#include "perf/bench.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "perf/bandwidth.hpp"
#include "run/version.hpp"

namespace softpair::perf {

BenchResult runBench(const BenchConfig& cfg) {
  omp_set_num_threads(cfg.threads);
  auto fluid = lattice::Fluid::create(cfg.box, cfg.fluid);
  BenchResult r;
  r.threads = cfg.threads;
  r.nodes = cfg.box.fluidNodes();
  r.steps = cfg.steps > 0 ? cfg.steps : std::max(4L, long(1.5e8 / double(r.nodes)));
  r.steps += r.steps % 2;  // whole AA pairs: even and odd sweeps differ in access pattern
  fluid->run(2);           // warm-up (page faults, link lists)
  for (int rep = 0; rep < std::max(cfg.repetitions, 1); ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    fluid->run(r.steps);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.mlups.push_back(double(r.nodes) * r.steps / s / 1e6);
  }
  r.mlups_median = median(r.mlups);
  r.mlups_best = *std::max_element(r.mlups.begin(), r.mlups.end());
  // Same thread count, working set as large as the populations.
  const double pop_bytes = double(r.nodes) * lattice::Q *
                           (cfg.fluid.precision == lattice::Precision::FP64 ? 8.0 : 4.0);
  fluid.reset();
  const BandwidthResult bw = triadBandwidth(std::size_t(pop_bytes), std::max(cfg.repetitions, 5));
  r.bandwidth_gbs = bw.median_gbs;
  r.bandwidth_best_gbs = bw.best_gbs;
  r.bytes_per_update = lattice::Fluid::create(boundary::periodicBox(1, 1, 1), cfg.fluid)->bytesPerUpdate();
  r.roofline_mlups = r.bandwidth_gbs * 1e9 / r.bytes_per_update / 1e6;
  r.roofline_fraction = r.mlups_median / r.roofline_mlups;
  return r;
}

std::string BenchResult::toJson(const BenchConfig& cfg) const {
  std::ostringstream o;
  o.precision(6);
  o << "{\"nx\": " << cfg.box.nodes[0] << ", \"ny\": " << cfg.box.nodes[1] << ", \"nz\": " << cfg.box.nodes[2]
    << ", \"precision\": \"" << lattice::name(cfg.fluid.precision) << "\", \"collision\": \""
    << lattice::name(cfg.fluid.collision) << "\", \"force\": \""
    << (cfg.fluid.force_field ? "field" : "uniform") << "\", \"threads\": " << threads
    << ", \"steps_per_repetition\": " << steps << ", \"mlups\": " << mlups_median
    << ", \"mlups_best\": " << mlups_best << ", \"mlups_repetitions\": [";
  for (std::size_t i = 0; i < mlups.size(); ++i) o << (i ? ", " : "") << mlups[i];
  o << "], \"bandwidth_gbs\": " << bandwidth_gbs << ", \"bandwidth_best_gbs\": " << bandwidth_best_gbs
    << ", \"bandwidth_method\": \"triad a=b+s*c, non-temporal stores, 24 B/element\""
    << ", \"bytes_per_update\": " << bytes_per_update << ", \"roofline_mlups\": " << roofline_mlups
    << ", \"roofline_fraction\": " << roofline_fraction << ", \"git_commit\": \"" << run::gitCommit()
    << "\", \"build\": \"" << run::buildDescription() << "\"}";
  return o.str();
}

}  // namespace softpair::perf
