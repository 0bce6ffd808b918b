#pragma once
// Analytic steady flows for the fluid rung of the validation ladder.

namespace softpair::analysis {

// Body-force-driven laminar flow in a rectangular duct (White, Viscous Fluid
// Flow, eq. 3-48 rearranged): half-widths bs <= bl along the short and long
// axes, coordinates s, l from the duct centre, force density G, dynamic
// viscosity mu. Written as the plane-channel parabola across the short side
// minus an exponentially converging correction, so the series is summed to
// round-off in a few hundred terms even next to the walls.
double rectangularDuctVelocity(double s, double l, double bs, double bl, double G, double mu);

// The same for a duct of half-widths w along y and h along z, at (y, z) from
// its centre: whichever side is shorter is the short axis.
inline double ductVelocityYZ(double y, double z, double w, double h, double G, double mu) {
  return h <= w ? rectangularDuctVelocity(z, y, h, w, G, mu) : rectangularDuctVelocity(y, z, w, h, G, mu);
}

// Plane Couette flow between a resting wall at z = 0 and a wall moving with uw
// at z = H.
inline double couetteVelocity(double z, double H, double uw) { return uw * z / H; }

}  // namespace softpair::analysis
