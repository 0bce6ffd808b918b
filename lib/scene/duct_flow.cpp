#include "scene/duct_flow.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "analysis/duct_flow.hpp"

namespace softpair::scene {

std::vector<double> runToSteadyProfile(lattice::Fluid& fluid, long interval, double tolerance, long max_steps) {
  const long ny = fluid.box().nodes[1], nz = fluid.box().nodes[2];
  std::vector<double> u(ny * nz, 0.0);
  for (;;) {
    fluid.run(interval);
    double change = 0, umax = 0;
    for (long z = 0; z < nz; ++z)
      for (long y = 0; y < ny; ++y) {
        const double ux = fluid.velocity(0, y, z)[0];
        change = std::max(change, std::fabs(ux - u[z * ny + y]));
        umax = std::max(umax, std::fabs(ux));
        u[z * ny + y] = ux;
      }
    if (!std::isfinite(umax)) throw std::runtime_error("duct flow became non-finite at step " + std::to_string(fluid.time()));
    if (change <= tolerance * umax || fluid.time() >= max_steps) return u;
  }
}

DuctFlowResult runDuctFlow(const DuctFlowConfig& cfg) {
  if (cfg.nodes_short < 2) throw std::invalid_argument("duct needs at least 2 nodes across its short side");
  if (!(cfg.aspect >= 1)) throw std::invalid_argument("duct aspect ratio w/h must be >= 1");
  if (!(cfg.reynolds > 0)) throw std::invalid_argument("duct Reynolds number must be > 0");
  const auto t0 = std::chrono::steady_clock::now();
  const long nz = cfg.nodes_short, ny = std::lround(cfg.aspect * nz);
  const double h = 0.5 * nz, w = 0.5 * ny, nu = cfg.fluid.viscosity(), mu = nu;
  // U_max from Re_c = U_max h / nu; G from the series solution's peak per unit force.
  const double u_target = cfg.reynolds * nu / h;
  const double peak_per_G = analysis::rectangularDuctVelocity(0, 0, h, w, 1.0, mu);
  DuctFlowResult r;
  r.body_force = u_target / peak_per_G;
  r.u_max_analytic = u_target;
  r.mach = u_target / std::sqrt(lattice::cs2);
  if (r.mach > 0.3)
    throw std::invalid_argument("duct flow: Ma = " + std::to_string(r.mach) +
                                " > 0.3 (Re_c too high for this resolution and tau)");
  auto p = cfg.fluid;
  p.body_force = {r.body_force, 0, 0};
  auto fluid = lattice::Fluid::create(boundary::ductBox(1, ny, nz), p);
  fluid->initialise([](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
  const std::vector<double> u = runToSteadyProfile(*fluid, 100, cfg.tolerance, cfg.max_steps);
  for (double ux : u) r.u_max = std::max(r.u_max, ux);
  r.steps = fluid->time();
  double se = 0, sa = 0;
  for (long z = 0; z < nz; ++z)
    for (long y = 0; y < ny; ++y) {
      const double ua = analysis::rectangularDuctVelocity(z + 0.5 - h, y + 0.5 - w, h, w, r.body_force, mu);
      se += (u[z * ny + y] - ua) * (u[z * ny + y] - ua);
      sa += ua * ua;
    }
  r.l2_error = std::sqrt(se / sa);
  for (long z = 0; z < nz; ++z) {
    const long y = ny / 2;
    const double yc = y + 0.5 - w;
    r.z.push_back((z + 0.5 - h) / h);
    r.uz_sim.push_back(u[z * ny + y]);
    r.uz_exact.push_back(analysis::rectangularDuctVelocity(z + 0.5 - h, yc, h, w, r.body_force, mu));
  }
  for (long y = 0; y < ny; ++y) {
    const long z = nz / 2;
    const double zc = z + 0.5 - h;
    r.y.push_back((y + 0.5 - w) / h);
    r.uy_sim.push_back(u[z * ny + y]);
    r.uy_exact.push_back(analysis::rectangularDuctVelocity(zc, y + 0.5 - w, h, w, r.body_force, mu));
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace softpair::scene
