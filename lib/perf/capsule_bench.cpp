#include "perf/capsule_bench.hpp"

#include <omp.h>

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>
#include <stdexcept>

#include "analysis/duct_flow.hpp"
#include "membrane/mesh.hpp"
#include "run/capsule_flow.hpp"
#include "run/version.hpp"

namespace softpair::perf {

CapsuleBenchResult runCapsuleBench(const CapsuleBenchConfig& cfg) {
  if (cfg.capsules < 1 || cfg.capsules > 8) throw std::invalid_argument("--capsules must be between 1 and 8");
  omp_set_num_threads(cfg.threads);
  auto fp = cfg.fluid;
  fp.force_field = true;
  boundary::Box box = cfg.box;
  const double nx = double(cfg.box.nodes[0]), ny = double(cfg.box.nodes[1]), nz = double(cfg.box.nodes[2]);
  if (nx < cfg.capsules * 3 * cfg.radius || ny < 3 * cfg.radius || nz < 3 * cfg.radius)
    throw std::invalid_argument("box too small for the capsules");
  double yc = 0.5 * (ny - 1);
  if (cfg.half) {
    if (cfg.box.nodes[1] % 2) throw std::invalid_argument("--half needs an even --ny");
    box.nodes[1] /= 2;
    box.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
    yc = -0.5;
  }
  if (!(cfg.re_c >= 0)) throw std::invalid_argument("--re-c must be >= 0");
  // The duct's steady flow, as a run starts from it (run/scene_run.cpp):
  // U_max = Re_c nu / h (h = nz/2), the force that drives it and the series
  // profile, centred on the whole box's axis (the half box's y = -1/2).
  const double h = 0.5 * nz, w = 0.5 * ny;
  const double u_max = cfg.re_c * fp.viscosity() / h;
  const double g = u_max / analysis::ductVelocityYZ(0, 0, w, h, 1.0, fp.viscosity());
  fp.body_force = {g, 0, 0};
  const double zc = 0.5 * (nz - 1);
  auto fluid = lattice::Fluid::create(box, fp);
  fluid->initialise([&](long, long y, long z, double& rho, lattice::Vec3& u) {
    const double sy = double(y) - yc, sz = double(z) - zc;
    rho = 1;
    u = {analysis::ductVelocityYZ(sy, sz, w, h, g, fp.viscosity()), 0, 0};
  });
  membrane::CapsuleParams cp;
  // The duct pairs' capsule (paper §4.1): La = kappa_s a / (rho nu^2) = 10,
  // kappa_alpha = 2 kappa_s, kappa_b = 0.00287 kappa_s a^2 (reduced moduli).
  const double kappa_s = 10 * fp.viscosity() * fp.viscosity() / cfg.radius;
  cp.law = membrane::ElasticLaw::skalak(kappa_s, 2 * kappa_s);
  cp.kappa_b = 0.00287 * kappa_s * cfg.radius * cfg.radius;
  std::vector<membrane::Capsule> caps;
  for (int c = 0; c < cfg.capsules; ++c) {
    const membrane::Vec3 centre(nx * (c + 0.5) / cfg.capsules, yc, 0.5 * (nz - 1) + (c % 2 ? 0.15 : -0.15) * nz);
    caps.emplace_back(membrane::icosphere(cfg.subdivisions, cfg.radius, centre), cp);
  }
  run::CapsuleFlowParams params;
  params.repulsion = membrane::defaultRepulsion(cp.kappa_b, cp.law.kappa_s);
  params.mirror_meshes = cfg.mirror;
  run::CapsuleFlow flow(std::move(fluid), std::move(caps), params);
  flow.run(4);  // warm-up
  const auto t0 = flow.phaseTimes();
  flow.run(cfg.steps);
  const auto t1 = flow.phaseTimes();
  CapsuleBenchResult r;
  r.steps = cfg.steps;
  r.vertices = flow.capsules()[0].numVertices();
  const double k = 1e3 / cfg.steps;
  r.fluid_ms = (t1.fluid - t0.fluid) * k;
  r.membrane_ms = (t1.membrane - t0.membrane) * k;
  r.spread_ms = (t1.spread - t0.spread) * k;
  r.interpolate_ms = (t1.interpolate - t0.interpolate) * k;
  r.overhead_fraction = (r.membrane_ms + r.spread_ms + r.interpolate_ms) / r.fluid_ms;
  return r;
}

std::string CapsuleBenchResult::toJson(const CapsuleBenchConfig& cfg) const {
  std::ostringstream o;
  o.precision(5);
  o << "{\"nx\": " << cfg.box.nodes[0] << ", \"ny\": " << cfg.box.nodes[1] << ", \"nz\": " << cfg.box.nodes[2]
    << ", \"half\": " << (cfg.half ? "true" : "false") << ", \"mirrored_meshes\": " << (cfg.half && cfg.mirror ? "true" : "false")
    << ", \"precision\": \"" << lattice::name(cfg.fluid.precision) << "\", \"capsules\": " << cfg.capsules
    << ", \"faces\": " << 20 * (1 << (2 * cfg.subdivisions)) << ", \"vertices_per_capsule\": " << vertices
    << ", \"radius\": " << cfg.radius << ", \"re_c\": " << cfg.re_c << ", \"threads\": " << cfg.threads << ", \"steps\": " << steps
    << ", \"fluid_ms\": " << fluid_ms << ", \"membrane_ms\": " << membrane_ms << ", \"spread_ms\": " << spread_ms
    << ", \"interpolate_ms\": " << interpolate_ms << ", \"overhead_fraction\": " << overhead_fraction
    << ", \"git_commit\": \"" << run::gitCommit() << "\"}";
  return o.str();
}

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double coupling(const CapsuleBenchResult& x) { return x.membrane_ms + x.spread_ms + x.interpolate_ms; }
double step(const CapsuleBenchResult& x) { return x.fluid_ms + coupling(x); }

// `rounds` times: configuration a, then b (so that the host's drifting
// bandwidth hits both), each result as a JSON line into o; the pairs in order.
template <class SetA, class SetB>
std::vector<std::pair<CapsuleBenchResult, CapsuleBenchResult>> alternate(CapsuleBenchConfig cfg, int rounds, SetA set_a,
                                                                         SetB set_b, std::ostringstream& o) {
  if (rounds < 1) throw std::invalid_argument("--repetitions must be >= 1");
  std::vector<std::pair<CapsuleBenchResult, CapsuleBenchResult>> out;
  for (int r = 0; r < rounds; ++r) {
    set_a(cfg);
    const auto a = runCapsuleBench(cfg);
    o << a.toJson(cfg) << "\n";
    set_b(cfg);
    const auto b = runCapsuleBench(cfg);
    o << b.toJson(cfg) << "\n";
    out.emplace_back(a, b);
  }
  return out;
}
}  // namespace

std::string compareMirror(CapsuleBenchConfig cfg, int rounds) {
  std::ostringstream o;
  const auto runs = alternate(
      cfg, rounds, [](CapsuleBenchConfig& c) { c.half = true, c.mirror = false; },
      [](CapsuleBenchConfig& c) { c.half = true, c.mirror = true; }, o);
  std::vector<double> whole_share, mirror_share, coupling_ratio, step_ratio;
  for (const auto& [whole, mirrored] : runs) {
    whole_share.push_back(whole.overhead_fraction);
    mirror_share.push_back(mirrored.overhead_fraction);
    coupling_ratio.push_back(coupling(mirrored) / coupling(whole));
    step_ratio.push_back(step(mirrored) / step(whole));
  }
  o.precision(4);
  o << "{\"summary\": \"half box: meshes by halves against whole meshes\", \"rounds\": " << rounds
    << ", \"coupling_share_whole_meshes_median\": " << median(whole_share)
    << ", \"coupling_share_mirrored_median\": " << median(mirror_share)
    << ", \"mirrored_over_whole_coupling_median\": " << median(coupling_ratio)
    << ", \"mirrored_over_whole_coupled_step_median\": " << median(step_ratio) << ", \"git_commit\": \""
    << run::gitCommit() << "\"}";
  return o.str();
}

std::string compareHalfBox(CapsuleBenchConfig cfg, int rounds) {
  std::ostringstream o;
  const auto runs = alternate(
      cfg, rounds, [](CapsuleBenchConfig& c) { c.half = false; }, [](CapsuleBenchConfig& c) { c.half = true; }, o);
  std::vector<double> fluid_ratio, step_ratio, whole_share, half_share;
  for (const auto& [whole, half] : runs) {
    fluid_ratio.push_back(half.fluid_ms / whole.fluid_ms);
    step_ratio.push_back(step(half) / step(whole));
    whole_share.push_back(whole.overhead_fraction);
    half_share.push_back(half.overhead_fraction);
  }
  o.precision(4);
  o << "{\"summary\": \"half box against whole box\", \"rounds\": " << rounds
    << ", \"half_over_whole_fluid_step_median\": " << median(fluid_ratio)
    << ", \"half_over_whole_coupled_step_median\": " << median(step_ratio)
    << ", \"coupling_share_whole_median\": " << median(whole_share)
    << ", \"coupling_share_half_median\": " << median(half_share) << ", \"git_commit\": \"" << run::gitCommit()
    << "\"}";
  return o.str();
}

}  // namespace softpair::perf
