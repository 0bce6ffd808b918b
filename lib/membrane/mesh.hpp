#pragma once
// Closed triangle meshes for capsule membranes: storage, the icosphere
// generator, OFF input/output, and the edge table used by the bending model.
//
// Conventions (see shared/design/conventions.md):
// - faces are vertex-index triples ordered counter-clockwise seen from outside,
//   so (x1 - x0) x (x2 - x0) points out of the enclosed volume;
// - a capsule mesh must be closed (every edge shared by exactly two faces) and
//   consistently oriented (the two faces traverse their shared edge in opposite
//   directions); checkClosedOriented() enforces this and that the orientation is
//   outward (positive enclosed volume).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace softpair::membrane {

using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;

  int numVertices() const { return static_cast<int>(vertices.size()); }
  int numFaces() const { return static_cast<int>(faces.size()); }
};

// An edge shared by two faces. faceA traverses it a -> b, faceB traverses it
// b -> a; c is the vertex of faceA opposite the edge, d the vertex of faceB
// opposite the edge. Each undirected edge appears once.
struct Edge {
  int a = -1, b = -1;
  int faceA = -1, faceB = -1;
  int c = -1, d = -1;
};

// Icosphere: the regular icosahedron refined `subdivisions` times by splitting
// every triangle into four at its edge midpoints, all vertices projected on the
// sphere of radius `radius` about `centre`. Faces: 20 * 4^k (k = 3: 1280,
// k = 4: 5120, k = 5: 20480); vertices: 10 * 4^k + 2. Throws std::invalid_argument
// for k < 0, k > 8 or radius <= 0.
Mesh icosphere(int subdivisions, double radius, const Vec3& centre = Vec3::Zero());

// Reads an OFF file ("OFF" header, "nV nF nE" counts, nV lines "x y z",
// nF lines "3 i j k"; '#' starts a comment). Throws std::runtime_error naming
// the file and the 1-based line for anything malformed (missing header, bad
// counts, non-numeric values, non-triangular faces, out-of-range indices).
// It does not check closedness: call checkClosedOriented() for that.
Mesh loadOff(const std::string& path);
void saveOff(const Mesh& mesh, const std::string& path);

// Edge table (each undirected edge once, ordered by first appearance in the
// face list, so the order is deterministic). Throws std::runtime_error if the
// mesh is not closed, not manifold (an edge with more than two faces) or not
// consistently oriented, naming the offending edge's vertices.
std::vector<Edge> buildEdges(const Mesh& mesh);

// Full validity check of a capsule mesh: indices in range, no repeated index
// within a face, no unused vertex, closed, manifold, consistently oriented and
// outward (positive signed volume). Throws std::runtime_error with the reason.
void checkClosedOriented(const Mesh& mesh);

// Unnormalised face normal (x1 - x0) x (x2 - x0): twice the area times the unit normal.
inline Vec3 faceNormal(const std::vector<Vec3>& x, const Face& f) {
  return (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
}

// Mean edge length (each undirected edge once).
double meanEdgeLength(const Mesh& mesh);

}  // namespace softpair::membrane
