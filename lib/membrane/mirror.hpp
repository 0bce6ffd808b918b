#pragma once
// A mesh mirror-symmetric about a plane x[axis] = plane: every vertex, face
// and edge has a twin (itself when it lies on, or straddles, the plane).
// On a symmetry plane of the flow (a half box, README "Half the box by
// symmetry") a capsule centred on the plane stays symmetric, so its membrane
// forces need only one of each twin pair: the twin's force is the mirror
// image. Capsule::addForces then computes half the elements and edges, and
// the coupling spreads and interpolates at the kept half's vertices only.
#include <optional>
#include <vector>

#include "membrane/mesh.hpp"

namespace softpair::membrane {

struct MeshMirror {
  int axis = 1;
  double plane = 0;
  int keep = 1;  // +1: the vertices with x[axis] >= plane are kept, -1: <=
  std::vector<int> vertexTwin, faceTwin, edgeTwin;
  std::vector<char> kept;  // per vertex: on the kept side (the plane included)
  // One of each twin pair (and every self-twin), in increasing index order.
  std::vector<int> faces, edges;

  // Component by component, not r[axis] = ...: writing one component at a
  // variable index went through the stack, and reloading the vector stalled
  // on store forwarding (perf, session 14).
  Vec3 reflect(const Vec3& x) const {
    return Vec3(axis == 0 ? 2 * plane - x[0] : x[0], axis == 1 ? 2 * plane - x[1] : x[1],
                axis == 2 ? 2 * plane - x[2] : x[2]);
  }
  // A force or velocity: the normal component negated.
  Vec3 reflectVector(const Vec3& v) const {
    return Vec3(axis == 0 ? -v[0] : v[0], axis == 1 ? -v[1] : v[1], axis == 2 ? -v[2] : v[2]);
  }
  bool selfFace(int f) const { return faceTwin[f] == f; }
  bool selfEdge(int e) const { return edgeTwin[e] == e; }
  // x[v] = reflect(x[twin]) for every vertex off the kept side, and a vertex
  // on the plane back onto it, so that the positions are exact mirror images.
  void symmetrise(std::vector<Vec3>& x) const;
};

// The mirror of `mesh` (positions x) about x[axis] = plane, keeping the side
// `keep`; none when some vertex has no twin within `tol` (the shape is not
// symmetric), or the twins do not map faces onto faces.
std::optional<MeshMirror> findMirror(const std::vector<Vec3>& x, const std::vector<Face>& faces,
                                     const std::vector<Edge>& edges, int axis, double plane, int keep, double tol);

}  // namespace softpair::membrane
