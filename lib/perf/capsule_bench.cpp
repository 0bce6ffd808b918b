#include "perf/capsule_bench.hpp"

#include <omp.h>

#include <sstream>
#include <stdexcept>

#include "membrane/mesh.hpp"
#include "run/capsule_flow.hpp"
#include "run/version.hpp"

namespace softpair::perf {

CapsuleBenchResult runCapsuleBench(const CapsuleBenchConfig& cfg) {
  if (cfg.capsules < 1 || cfg.capsules > 8) throw std::invalid_argument("--capsules must be between 1 and 8");
  omp_set_num_threads(cfg.threads);
  auto fp = cfg.fluid;
  fp.force_field = true;
  auto fluid = lattice::Fluid::create(cfg.box, fp);
  fluid->initialise([](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
  const double nx = double(cfg.box.nodes[0]), ny = double(cfg.box.nodes[1]), nz = double(cfg.box.nodes[2]);
  if (nx < cfg.capsules * 3 * cfg.radius || ny < 3 * cfg.radius || nz < 3 * cfg.radius)
    throw std::invalid_argument("box too small for the capsules");
  membrane::CapsuleParams cp;
  cp.law = membrane::ElasticLaw::skalak(1e-3, 2e-3);
  cp.kappa_b = 0.00287 * 1e-3 * cfg.radius * cfg.radius;
  std::vector<membrane::Capsule> caps;
  for (int c = 0; c < cfg.capsules; ++c) {
    const membrane::Vec3 centre(nx * (c + 0.5) / cfg.capsules, 0.5 * (ny - 1), 0.5 * (nz - 1) + (c % 2 ? 0.15 : -0.15) * nz);
    caps.emplace_back(membrane::icosphere(cfg.subdivisions, cfg.radius, centre), cp);
  }
  run::CapsuleFlowParams params;
  params.repulsion = membrane::defaultRepulsion(cp.kappa_b, cp.law.kappa_s);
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
    << ", \"precision\": \"" << lattice::name(cfg.fluid.precision) << "\", \"capsules\": " << cfg.capsules
    << ", \"faces\": " << 20 * (1 << (2 * cfg.subdivisions)) << ", \"vertices_per_capsule\": " << vertices
    << ", \"radius\": " << cfg.radius << ", \"threads\": " << cfg.threads << ", \"steps\": " << steps
    << ", \"fluid_ms\": " << fluid_ms << ", \"membrane_ms\": " << membrane_ms << ", \"spread_ms\": " << spread_ms
    << ", \"interpolate_ms\": " << interpolate_ms << ", \"overhead_fraction\": " << overhead_fraction
    << ", \"git_commit\": \"" << run::gitCommit() << "\"}";
  return o.str();
}

}  // namespace softpair::perf
