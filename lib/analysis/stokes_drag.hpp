#pragma once
// Stokes drag of a sphere in a simple cubic periodic array, and the radius a
// measured drag implies (the hydrodynamic radius of an immersed-boundary capsule).
namespace softpair::analysis {

// K(phi) = F / (6 pi mu R U) for a simple cubic array of spheres of volume
// fraction phi, U the sphere velocity relative to the cell's mean velocity
// (zero total momentum). Sangani & Acrivos (1982) series in chi = phi^(1/3):
// 1/K = 1 - 1.7601 chi + chi^3 - 1.5593 chi^6 + 3.9799 chi^8 - 3.0734 chi^10;
// its first three terms are Hasimoto's (1959). Within 0.1 % of Zick & Homsy
// (1982) up to phi = 0.064 (paper/literature_notes.md, section 3).
// Throws std::invalid_argument outside 0 <= phi <= 0.125 (beyond, the series
// is off by 0.8 % at 0.216 and worse after).
double periodicDragFactor(double phi);

// The radius R with F = 6 pi mu R U K(4 pi R^3 / (3 L^3)) for a sphere of the
// array of cubic period L (lattice units), solved by bisection. Throws if no
// R with phi <= 0.125 matches.
double hydrodynamicRadius(double force, double velocity, double viscosity, double period);

}  // namespace softpair::analysis
