#pragma once
// A capsule: closed rest mesh + per-element reference data + constitutive law
// + bending + optional volume penalty, and the current vertex positions.
// Forces are accumulated (+=) into a caller-owned per-vertex array, element by
// element and edge by edge in a fixed order: serial and bit-reproducible.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "membrane/bending.hpp"
#include "membrane/elasticity.hpp"
#include "membrane/mesh.hpp"
#include "membrane/mirror.hpp"
#include "membrane/volume.hpp"

namespace softpair::membrane {

enum class BendingReference {
  RestShape,  // θ0 from the rest mesh: the rest sphere is bending-free (conventions.md)
  Flat        // θ0 = 0, i.e. spontaneous curvature H0 = 0
};

struct CapsuleParams {
  ElasticLaw law{};
  double kappa_b = 0.0;  // bending modulus (paper eq. 3); 0 = no bending
  BendingReference bending_reference = BendingReference::RestShape;
  double kappa_v = 0.0;  // volume penalty modulus κV; 0 = no penalty
  // An inverted element (its normal against its neighbours'): Fail throws
  // ElementError; Count goes on and counts it (invertedElements()). The FE
  // forces are defined for a flipped triangle too (I1, I2 do not see the
  // flip, pitfalls.md) and the paper's method reports no such check; a
  // degenerate element or a non-finite position fails either way.
  enum class Inversion { Fail, Count } inversion = Inversion::Fail;
  void validate() const;  // throws std::invalid_argument
};

struct CapsuleEnergies {
  double elastic = 0, bending = 0, volume = 0;
  double total() const { return elastic + bending + volume; }
};

// Thrown when an element is degenerate or inverted; carries its index.
class ElementError : public std::runtime_error {
 public:
  ElementError(int element, ElementState state);
  int element() const { return element_; }
  ElementState state() const { return state_; }

 private:
  int element_;
  ElementState state_;
};

struct CapsuleDiagnostics {
  double volume = 0, area = 0;          // current
  double volumeRest = 0, areaRest = 0;  // rest
  Vec3 centroid = Vec3::Zero();         // of the enclosed volume
  Mat3 inertia = Mat3::Zero();          // about the centroid, unit density
  EquivalentEllipsoid ellipsoid{};
  double minI2 = 0, maxI2 = 0;  // range of the area invariant (A/A0)² - 1
  double maxI1 = 0;             // largest shear invariant
  double maxEdgeStretch = 0;    // max |l/l0| over edges
  double minEdgeStretch = 0;
  CapsuleEnergies energy{};
};

class Capsule {
 public:
  // Validates the mesh (checkClosedOriented) and params, and builds the
  // reference data from the rest positions. Throws std::invalid_argument
  // naming the element for a degenerate rest triangle.
  Capsule(Mesh rest, CapsuleParams params);

  const Mesh& restMesh() const { return rest_; }
  const CapsuleParams& params() const { return params_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<ReferenceTriangle>& reference() const { return ref_; }
  const std::vector<double>& restAngles() const { return theta0_; }
  double restVolume() const { return V0_; }
  double restArea() const { return A0_; }
  int numVertices() const { return rest_.numVertices(); }
  int numFaces() const { return rest_.numFaces(); }

  // Current positions (start at the rest positions).
  std::vector<Vec3>& positions() { return x_; }
  const std::vector<Vec3>& positions() const { return x_; }

  // Adds the membrane forces at positions x into f (f.size() == numVertices())
  // and returns the energies. Throws ElementError (degenerate/inverted) before
  // touching f.
  CapsuleEnergies addForces(const std::vector<Vec3>& x, std::vector<Vec3>& f) const;
  CapsuleEnergies addForces(std::vector<Vec3>& f) const { return addForces(x_, f); }
  // Energies only (same expressions; no element check).
  CapsuleEnergies energies(const std::vector<Vec3>& x) const;
  CapsuleEnergies energies() const { return energies(x_); }

  // Degenerate or inverted elements at x, in index order. Inversion is the
  // deformed normal against the area-weighted normals of the three
  // edge-neighbouring faces (rotation invariant, see elasticity.hpp).
  std::vector<std::pair<int, ElementState>> badElements(const std::vector<Vec3>& x) const;
  // Throws ElementError for the first bad element (with Inversion::Count,
  // the first degenerate one) and returns how many are inverted.
  int checkElements(const std::vector<Vec3>& x) const;
  // Inverted elements at the last addForces() (0 unless Inversion::Count).
  int invertedElements() const { return inverted_; }

  CapsuleDiagnostics diagnostics(const std::vector<Vec3>& x) const;
  CapsuleDiagnostics diagnostics() const { return diagnostics(x_); }

  // On a symmetry plane of the flow (mirror.hpp): addForces then computes one
  // element and one edge of each twin pair, gives the kept vertices their
  // whole force and the others its mirror image, and checks only those
  // elements (a twin's state is the mirror of its own). The caller keeps the
  // positions symmetric (MeshMirror::symmetrise). Throws std::invalid_argument
  // if the mirror is not of this mesh.
  void setMirror(std::optional<MeshMirror> m);
  const MeshMirror* mirror() const { return mirror_ ? &*mirror_ : nullptr; }

 private:
  CapsuleEnergies addMirroredForces(const std::vector<Vec3>& x, std::vector<Vec3>& f) const;

  Mesh rest_;
  CapsuleParams params_;
  std::vector<Edge> edges_;
  std::vector<ReferenceTriangle> ref_;
  std::vector<std::array<int, 3>> faceNeighbours_;
  std::vector<double> theta0_;
  std::vector<double> edgeRest_;
  double V0_ = 0, A0_ = 0;
  std::vector<Vec3> x_;
  std::optional<MeshMirror> mirror_;
  // With a mirror: the faces whose normals the element check needs (the
  // checked ones and their neighbours, in index order), and the normals'
  // scratch (one capsule is never checked on two threads at once).
  std::vector<int> normalFaces_;
  mutable std::vector<Vec3> normals_;
  mutable int inverted_ = 0;  // of the last addForces (one capsule per thread: no sharing)
};

}  // namespace softpair::membrane
