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

}  // namespace softpair::membrane
