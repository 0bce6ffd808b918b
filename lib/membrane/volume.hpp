#pragma once
// Geometry of the enclosed volume of a closed, outward-oriented triangle mesh,
// from face integrals (divergence theorem: each face with a fixed origin o
// spans a signed tetrahedron; the signed tetrahedra tile the enclosed volume).
// Positions must be unwrapped (pitfalls.md, periodic axes).
//
// Also: the equivalent-ellipsoid semi-axes and Taylor deformation from the
// inertia tensor of the enclosed homogeneous volume (pitfalls.md: not from the
// vertices), and the optional volume penalty E = κV (V - V0)²/(2 V0).
#include <vector>

#include <Eigen/Core>

#include "membrane/mesh.hpp"

namespace softpair::membrane {

using Mat3 = Eigen::Matrix3d;

double enclosedVolume(const std::vector<Vec3>& x, const std::vector<Face>& faces);
double surfaceArea(const std::vector<Vec3>& x, const std::vector<Face>& faces);

struct VolumeMoments {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();  // centre of the enclosed homogeneous volume
  // Inertia tensor about the centroid for unit density:
  // I = ∫ (|r|² 𝟙 - r rᵀ) dV, r = x - centroid.
  Mat3 inertia = Mat3::Zero();
};
// Throws std::runtime_error if the volume is not positive.
VolumeMoments volumeMoments(const std::vector<Vec3>& x, const std::vector<Face>& faces);

// Equivalent ellipsoid: the homogeneous ellipsoid with the same inertia tensor.
// Its principal moments are I_i = V/5 (L_j² + L_k²), hence
// L_i = sqrt(5/(2V) (I_j + I_k - I_i)). Semi-axes sorted descending, with
// their unit axes in the matching columns.
struct EquivalentEllipsoid {
  Vec3 semiAxes = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
};
EquivalentEllipsoid equivalentEllipsoid(const VolumeMoments& m);

// Taylor deformation D = (L - B)/(L + B) in the plane spanned by `flow` and
// `gradient` (e.g. x and z for shear along x with walls in z): of the three
// principal axes the one most aligned with the plane normal is left out, L and
// B are the larger and smaller of the remaining two. The inclination angle is
// the angle of the L axis from `flow` towards `gradient`, in (-90°, 90°],
// returned in radians.
struct TaylorDeformation {
  double D = 0, L = 0, B = 0;
  double inclination = 0;  // radians
};
TaylorDeformation taylorDeformation(const VolumeMoments& m, const Vec3& flow, const Vec3& gradient);

// Taylor deformation of the membrane's trace in the plane through `centre`
// spanned by `flow` and `gradient` (the profile boundary-integral studies such
// as Ramanujan & Pozrikidis 1998 measure): the mesh edges that cross the plane
// give the trace points; L and B are their largest and smallest distances from
// `centre`, the inclination is the direction of the farthest point. Equals the
// ellipsoid-based value for an ellipsoid; differs for non-ellipsoidal shapes.
// Throws if fewer than 3 edges cross the plane.
TaylorDeformation profileDeformation(const std::vector<Vec3>& x, const std::vector<Face>& faces, const Vec3& centre,
                                     const Vec3& flow, const Vec3& gradient);

// Volume penalty E = κV (V - V0)²/(2 V0) (pitfalls.md, "Volume"), with
// F_i = -κV (V - V0)/V0 ∂V/∂x_i, ∂V/∂x_i = (1/6) Σ_{faces (i,j,k)} x_j × x_k.
double volumePenaltyEnergy(const std::vector<Vec3>& x, const std::vector<Face>& faces, double V0,
                           double kappa_v);
// Accumulates into f; returns the energy.
double addVolumePenaltyForces(const std::vector<Vec3>& x, const std::vector<Face>& faces, double V0,
                              double kappa_v, std::vector<Vec3>& f);

}  // namespace softpair::membrane
