#pragma once
// The capsule-free duct scene: body-force-driven flow in a rectangular duct at
// a given channel Reynolds number, run to steady state. Used by `make demo`
// until capsules exist, and as the flow the duct scenes start from.
#include <string>
#include <vector>

#include "lattice/fluid.hpp"

namespace softpair::scene {

struct DuctFlowConfig {
  long nodes_short = 40;   // fluid nodes across the short side 2h (z); the paper has 80 (a = 16)
  double aspect = 2.0;     // w/h: 2w = aspect * 2h nodes across y
  double reynolds = 10.0;  // Re_c = U_max h / nu, reference length h (conventions.md)
  lattice::FluidParams fluid;  // tau, collision, precision; body force is derived
  double tolerance = 1e-9;     // relative profile change per check interval
  long max_steps = 200000;
};

struct DuctFlowResult {
  long steps = 0;
  double body_force = 0, u_max = 0, u_max_analytic = 0, mach = 0;
  double l2_error = 0;  // relative, whole cross-section, against the series solution
  // Profiles through the centre: along z at the middle of y, along y at the middle of z.
  std::vector<double> z, uz_sim, uz_exact, y, uy_sim, uy_exact;  // positions in units of h
  double wall_seconds = 0;
};

DuctFlowResult runDuctFlow(const DuctFlowConfig& cfg);

// Steps a duct fluid (1 node along x) until its axial velocity profile
// changes by at most `tolerance` relative to its peak per `interval` steps, or
// `max_steps` is reached; returns u_x over the cross-section ([z][y]). Throws
// std::runtime_error if the profile becomes non-finite.
std::vector<double> runToSteadyProfile(lattice::Fluid& fluid, long interval, double tolerance, long max_steps);

}  // namespace softpair::scene
