// Tests of lib/membrane/mirror and Capsule::setMirror: an icosphere centred on
// a plane is its own mirror image (every vertex, face and edge has a twin);
// a shape that is not symmetric has no mirror; and the forces and energies
// computed by halves equal the whole mesh's to round-off, on a large,
// mirror-symmetric deformation, for every term (Skalak, bending, volume).
#include "membrane/mirror.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "membrane/capsule.hpp"
#include "membrane/checks.hpp"

using namespace softpair::membrane;

namespace {

constexpr double kPlane = -0.5;  // a half box's low symmetry face (lattice units)

Mesh onPlane(int subdivisions) { return icosphere(subdivisions, 5.0, Vec3(3.0, kPlane, 2.0)); }

// Stretched and sheared in the x-z plane, and waved along y symmetrically:
// large strains that keep the mirror symmetry about y = kPlane exact.
std::vector<Vec3> symmetricDeformation(const std::vector<Vec3>& x) {
  std::vector<Vec3> out = x;
  for (auto& p : out) {
    const double dy = p[1] - kPlane;
    const double px = p[0] - 3.0, pz = p[2] - 2.0;
    p[0] = 3.0 + 1.3 * px + 0.2 * pz + 0.3 * std::cos(0.4 * dy);
    p[2] = 2.0 + 0.85 * pz + 0.1 * dy * dy;
    p[1] = kPlane + dy * (1.0 + 0.05 * pz);
  }
  return out;
}

}  // namespace

TEST(MeshMirror, IcosphereOnThePlaneIsItsOwnMirror) {
  for (int k : {3, 4}) {
    const Mesh m = onPlane(k);
    const auto edges = buildEdges(m);
    const auto mm = findMirror(m.vertices, m.faces, edges, 1, kPlane, 1, 1e-9);
    ASSERT_TRUE(mm.has_value()) << k;
    int on_plane = 0, kept = 0;
    for (int v = 0; v < m.numVertices(); ++v) {
      const int t = mm->vertexTwin[v];
      EXPECT_EQ(mm->vertexTwin[t], v);
      EXPECT_LE((mm->reflect(m.vertices[v]) - m.vertices[t]).norm(), 1e-12);
      on_plane += t == v;
      kept += mm->kept[v];
    }
    // The plane y = 0 of the icosphere holds 2^k * 4 vertices (a great circle).
    EXPECT_EQ(on_plane, 4 << k);
    EXPECT_EQ(kept, (m.numVertices() + on_plane) / 2);
    // One of each twin pair, every self-twin once.
    int self_faces = 0, self_edges = 0;
    for (int f : mm->faces) self_faces += mm->selfFace(f);
    for (int e : mm->edges) self_edges += mm->selfEdge(e);
    EXPECT_EQ(int(mm->faces.size()), (m.numFaces() + self_faces) / 2);
    EXPECT_EQ(int(mm->edges.size()), (int(edges.size()) + self_edges) / 2);
  }
}

TEST(MeshMirror, AnAsymmetricShapeHasNone) {
  const Mesh m = onPlane(3);
  const auto edges = buildEdges(m);
  // Off the plane by 0.1, and on it but tilted in the x-y plane.
  EXPECT_FALSE(findMirror(m.vertices, m.faces, edges, 1, kPlane + 0.1, 1, 1e-9).has_value());
  std::vector<Vec3> tilted = m.vertices;
  for (auto& p : tilted) p[0] += 0.2 * (p[1] - kPlane);
  EXPECT_FALSE(findMirror(tilted, m.faces, edges, 1, kPlane, 1, 1e-9).has_value());
  EXPECT_THROW(findMirror(m.vertices, m.faces, edges, 3, kPlane, 1, 1e-9), std::invalid_argument);
}

TEST(MeshMirror, ForcesByHalvesEqualTheWholeMesh) {
  const Mesh m = onPlane(3);
  CapsuleParams p;
  p.law = ElasticLaw::skalak(1e-3, 2e-3);
  p.kappa_b = 0.00287 * 1e-3 * 25;
  p.kappa_v = 0.5;
  const Capsule whole(m, p);
  Capsule half(m, p);
  half.setMirror(findMirror(m.vertices, m.faces, whole.edges(), 1, kPlane, 1, 1e-9));
  ASSERT_NE(half.mirror(), nullptr);
  std::vector<Vec3> x = symmetricDeformation(m.vertices);
  half.mirror()->symmetrise(x);
  std::vector<Vec3> fw(x.size(), Vec3::Zero()), fh(x.size(), Vec3::Zero());
  const auto Ew = whole.addForces(x, fw), Eh = half.addForces(x, fh);
  double fmax = 0, err = 0;
  for (std::size_t v = 0; v < x.size(); ++v) {
    fmax = std::max(fmax, fw[v].cwiseAbs().maxCoeff());
    err = std::max(err, (fh[v] - fw[v]).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(fmax, 1e-4);  // the deformation is large
  // FP64 round-off of sums over up to ~10 terms of this size.
  EXPECT_LE(err, 1e-12 * fmax);
  EXPECT_NEAR(Eh.elastic, Ew.elastic, 1e-12 * Ew.elastic);
  EXPECT_NEAR(Eh.bending, Ew.bending, 1e-12 * Ew.bending);
  EXPECT_NEAR(Eh.volume, Ew.volume, 1e-12 * std::max(1e-30, Ew.volume));
  EXPECT_GT(Ew.elastic, 0);
  EXPECT_GT(Ew.bending, 0);
  // The mirrored capsule checks its elements too: invert a kept element's
  // vertex through the surface and the check names an element.
  std::vector<Vec3> bad = x;
  int v = 0;
  while (!(half.mirror()->kept[v] && half.mirror()->vertexTwin[v] != v)) ++v;
  bad[v] = Vec3(3.0, kPlane, 2.0) + 0.5 * (bad[v] - Vec3(3.0, kPlane, 2.0)) * -1.0;
  half.mirror()->symmetrise(bad);
  std::vector<Vec3> f(x.size(), Vec3::Zero());
  EXPECT_THROW(half.addForces(bad, f), ElementError);
}

// Counting inverted elements by halves (CapsuleParams::Inversion::Count): a
// checked element stands for its twin, so a flip off the plane and its mirror
// image count 2, as on the whole mesh.
TEST(MeshMirror, InvertedElementsCountAsOnTheWholeMesh) {
  const Mesh m = onPlane(3);
  CapsuleParams p;
  p.law = ElasticLaw::skalak(1e-3, 2e-3);
  p.inversion = CapsuleParams::Inversion::Count;
  const Capsule whole(m, p);
  Capsule half(m, p);
  half.setMirror(findMirror(m.vertices, m.faces, whole.edges(), 1, kPlane, 1, 1e-9));
  ASSERT_NE(half.mirror(), nullptr);
  const auto& mm = *half.mirror();
  // A kept face with no vertex on the plane, its first vertex moved across
  // the opposite edge (tangentially: the face flips alone), and the twin
  // vertex moved to the mirror image.
  int face = -1;
  for (int f : mm.faces) {
    const auto& fc = m.faces[f];
    bool off = !mm.selfFace(f);
    for (int k = 0; k < 3; ++k) off = off && mm.vertexTwin[fc[k]] != fc[k] && mm.kept[fc[k]];
    if (off) {
      face = f;
      break;
    }
  }
  ASSERT_GE(face, 0);
  std::vector<Vec3> x = m.vertices;
  const auto& fc = m.faces[face];
  const Vec3 mid = 0.5 * (x[fc[1]] + x[fc[2]]);
  x[fc[0]] = mid + 0.15 * (mid - x[fc[0]]);
  mm.symmetrise(x);
  std::vector<Vec3> fw(x.size(), Vec3::Zero()), fh(x.size(), Vec3::Zero());
  whole.addForces(x, fw);
  half.addForces(x, fh);
  ASSERT_EQ(whole.badElements(x).size(), 2u);
  EXPECT_EQ(whole.invertedElements(), 2);
  EXPECT_EQ(half.invertedElements(), 2);
}

TEST(MeshMirror, SetMirrorRefusesAnotherMesh) {
  const Mesh small = onPlane(2), large = onPlane(3);
  Capsule c(large, CapsuleParams{});
  const auto mm = findMirror(small.vertices, small.faces, buildEdges(small), 1, kPlane, 1, 1e-9);
  ASSERT_TRUE(mm.has_value());
  EXPECT_THROW(c.setMirror(mm), std::invalid_argument);
}
