#pragma once
// Dihedral-angle bending (paper eq. 3 discretised as in Krüger's code, see
// pitfalls.md "Bending"): E = √3 κb Σ_edges (θ - θ0)², each edge (pair of
// adjacent faces) once, θ the signed angle between the outward normals of the
// two faces, θ0 the same angle in the rest mesh.
//
// On a sphere with θ0 = 0 (H0 = 0) this gives ≈ 1.035 × 8πκb on icospheres
// instead of the continuum 8πκb: the model is geometry-bound (pitfalls.md),
// tested in bending_test.cpp.
//
// Sign convention: θ > 0 where the surface is convex (bends away from the
// outward normal, as everywhere on a sphere), θ ∈ (-π, π].
#include <vector>

#include "membrane/mesh.hpp"

namespace softpair::membrane {

// Signed dihedral angle at edge e for positions x, computed as
// atan2((n̂A × n̂B)·ê, n̂A·n̂B), which stays accurate near 0 and ±π (no acos).
double dihedralAngle(const std::vector<Vec3>& x, const Edge& e);

// Rest angles θ0 of every edge (flat = true: all zero, i.e. H0 = 0).
std::vector<double> restAngles(const std::vector<Vec3>& x_rest, const std::vector<Edge>& edges,
                               bool flat = false);

// √3 κb (θ - θ0)² for one edge, and the same with forces: F = -∂E/∂x on the
// four vertices e.a, e.b, e.c, e.d, in that order. Δθ is wrapped into (-π, π]
// so that a rest angle near ±π cannot produce a spurious 2π jump (pitfalls.md).
double edgeBendingEnergy(const std::vector<Vec3>& x, const Edge& e, double theta0, double kappa_b);
double edgeBendingForces(const std::vector<Vec3>& x, const Edge& e, double theta0, double kappa_b,
                         Vec3 (&force)[4]);

// Sum over edges; forces are accumulated (+=) into f (size = x.size()), in
// edge order (deterministic). Both return the energy.
double bendingEnergy(const std::vector<Vec3>& x, const std::vector<Edge>& edges,
                     const std::vector<double>& theta0, double kappa_b);
double addBendingForces(const std::vector<Vec3>& x, const std::vector<Edge>& edges,
                        const std::vector<double>& theta0, double kappa_b, std::vector<Vec3>& f);

// A converging discretisation of eq. (3) with H0 = 0, energy only (a
// diagnostic: the solver's forces come from the dihedral model above). After
// Jülicher (J. Phys. II France 1996) / Gompper & Kroll: the integrated mean
// curvature of vertex v is M_v = (1/4) Σ_{edges at v} l_e θ_e and its area
// A_v = (1/3) Σ_{faces at v} A_f, so with H = 2 H_mean (the trace, eq. 3)
//   E = Σ_v (κb/2)(2 M_v/A_v)² A_v = 2 κb Σ_v M_v²/A_v,
// which is 8πκb for a sphere of any radius in the continuum limit.
double julicherBendingEnergy(const std::vector<Vec3>& x, const std::vector<Face>& faces,
                             const std::vector<Edge>& edges, double kappa_b);

}  // namespace softpair::membrane
