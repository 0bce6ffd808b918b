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
  r.bytes_per_update = fluid->bytesPerUpdate();
  r.steps = cfg.steps > 0 ? cfg.steps : std::max(4L, long(1.5e8 / double(r.nodes)));
  r.steps += r.steps % 2;  // whole AA pairs: even and odd sweeps differ in access pattern
  // Same thread count, working set as large as the populations.
  TriadProbe probe(std::size_t(double(r.nodes) * lattice::Q * (cfg.fluid.precision == lattice::Precision::FP64 ? 8 : 4)));
  fluid->run(2);  // warm-up (page faults, link lists)
  // Each repetition times the kernel and then the triad right after it, so a
  // drift of the shared machine's bandwidth hits both sides of the ratio.
  std::vector<double> bw, fraction, bw_update, fraction_update;
  const auto phases0 = fluid->phaseSeconds();
  for (int rep = 0; rep < std::max(cfg.repetitions, 1); ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    fluid->run(r.steps);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double mlups = double(r.nodes) * r.steps / s / 1e6;
    std::vector<double> probes;
    for (int k = 0; k < 3; ++k) probes.push_back(probe.measureGBs());
    const double gbs = *std::max_element(probes.begin(), probes.end());
    r.mlups.push_back(mlups);
    bw.push_back(gbs);
    fraction.push_back(mlups * r.bytes_per_update / 1e3 / gbs);
    std::vector<double> updates;
    for (int k = 0; k < 3; ++k) updates.push_back(probe.measureUpdateGBs());
    const double ugbs = *std::max_element(updates.begin(), updates.end());
    bw_update.push_back(ugbs);
    fraction_update.push_back(mlups * r.bytes_per_update / 1e3 / ugbs);
  }
  {
    const auto p1 = fluid->phaseSeconds();
    const double even = p1.even_sweep - phases0.even_sweep, odd = p1.odd_sweep - phases0.odd_sweep,
                 halo = p1.halo - phases0.halo;
    const double sweeps = double(r.nodes) * (r.steps / 2) * std::max(cfg.repetitions, 1) / 1e6;  // per parity
    r.even_sweep_mlups = even > 0 ? sweeps / even : 0;
    r.odd_sweep_mlups = odd > 0 ? sweeps / odd : 0;
    r.halo_fraction = halo / (even + odd + halo);
  }
  r.bandwidth_update_gbs = median(bw_update);
  r.roofline_fraction_update = median(fraction_update);
  r.mlups_median = median(r.mlups);
  r.mlups_best = *std::max_element(r.mlups.begin(), r.mlups.end());
  r.bandwidth_gbs = median(bw);
  r.bandwidth_best_gbs = *std::max_element(bw.begin(), bw.end());
  r.roofline_mlups = r.bandwidth_gbs * 1e9 / r.bytes_per_update / 1e6;
  r.roofline_fraction = median(fraction);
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
    << ", \"bandwidth_method\": \"triad a=b+s*c, non-temporal stores, 24 B/element, best of 3 after each kernel repetition\""
    << ", \"bytes_per_update\": " << bytes_per_update << ", \"roofline_mlups\": " << roofline_mlups
    << ", \"roofline_fraction\": " << roofline_fraction << ", \"bandwidth_update_gbs\": " << bandwidth_update_gbs
    << ", \"update_method\": \"in-place x = s x + t over the same arrays, ordinary stores, 16 B/element, best of 3 after each kernel repetition\""
    << ", \"roofline_fraction_update\": " << roofline_fraction_update
    << ", \"even_sweep_mlups\": " << even_sweep_mlups << ", \"odd_sweep_mlups\": " << odd_sweep_mlups
    << ", \"halo_fraction\": " << halo_fraction << ", \"git_commit\": \"" << run::gitCommit()
    << "\", \"build\": \"" << run::buildDescription() << "\"}";
  return o.str();
}

}  // namespace softpair::perf
