// Tests of lib/membrane/mesh: icosphere counts and geometry, closedness and
// orientation checks, OFF input errors.
#include "membrane/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

using namespace softpair::membrane;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  std::ofstream(name) << text;
  return name;
}

// Expects loadOff(path) to throw std::runtime_error whose message contains each needle.
void expectOffError(const std::string& path, std::initializer_list<std::string> needles) {
  try {
    loadOff(path);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "message: " << msg;
  }
}

const char* kTetra =
    "OFF\n"
    "# a tetrahedron, outward\n"
    "4 4 6\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

}  // namespace

TEST(Icosphere, CountsFollow20Times4PowK) {
  for (int k = 0; k <= 5; ++k) {
    const Mesh m = icosphere(k, 1.0);
    const long nf = 20L << (2 * k);
    EXPECT_EQ(m.numFaces(), nf) << "k = " << k;
    EXPECT_EQ(m.numVertices(), nf / 2 + 2) << "k = " << k;  // 10·4^k + 2
  }
  EXPECT_EQ(icosphere(3, 1.0).numFaces(), 1280);
  EXPECT_EQ(icosphere(4, 1.0).numFaces(), 5120);
  EXPECT_EQ(icosphere(5, 1.0).numFaces(), 20480);
}

TEST(Icosphere, OnSphereClosedOutwardEulerTwo) {
  const Vec3 c(3.0, -2.0, 7.5);
  const double a = 4.5;
  const Mesh m = icosphere(3, a, c);
  for (const auto& v : m.vertices) EXPECT_NEAR((v - c).norm(), a, 1e-12 * a);
  EXPECT_NO_THROW(checkClosedOriented(m));
  const auto edges = buildEdges(m);
  EXPECT_EQ(static_cast<int>(edges.size()) * 2, 3 * m.numFaces());
  EXPECT_EQ(m.numVertices() - static_cast<int>(edges.size()) + m.numFaces(), 2);
  for (const auto& f : m.faces) {
    const Vec3 centroid = (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0;
    EXPECT_GT(faceNormal(m.vertices, f).dot(centroid - c), 0.0);
  }
  // Edge table: faceA runs a->b with opposite c, faceB runs b->a with opposite d.
  for (const auto& e : edges) {
    auto has = [&](int fi, int i, int j, int o) {
      const Face& f = m.faces[fi];
      for (int k = 0; k < 3; ++k)
        if (f[k] == i && f[(k + 1) % 3] == j && f[(k + 2) % 3] == o) return true;
      return false;
    };
    EXPECT_TRUE(has(e.faceA, e.a, e.b, e.c));
    EXPECT_TRUE(has(e.faceB, e.b, e.a, e.d));
  }
  // Mean edge length of the k = 3 icosphere: about the equilateral value with
  // the same total area, sqrt(16π/(1280√3)) a = 0.1506 a.
  const double h = meanEdgeLength(m);
  EXPECT_GT(h, 0.14 * a);
  EXPECT_LT(h, 0.16 * a);
}

TEST(Icosphere, RejectsBadArguments) {
  EXPECT_THROW(icosphere(-1, 1.0), std::invalid_argument);
  EXPECT_THROW(icosphere(2, 0.0), std::invalid_argument);
  EXPECT_THROW(icosphere(2, -1.0), std::invalid_argument);
}

TEST(MeshCheck, DetectsOpenFlippedInwardAndUnused) {
  const Mesh good = icosphere(1, 1.0);
  {
    Mesh m = good;
    m.faces.pop_back();
    try {
      checkClosedOriented(m);
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    }
  }
  {
    Mesh m = good;
    std::swap(m.faces[7][1], m.faces[7][2]);
    try {
      checkClosedOriented(m);
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("consistently oriented"), std::string::npos) << e.what();
    }
  }
  {
    Mesh m = good;
    for (auto& f : m.faces) std::swap(f[1], f[2]);
    try {
      checkClosedOriented(m);
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("inward"), std::string::npos) << e.what();
    }
  }
  {
    Mesh m = good;
    m.vertices.push_back(Vec3(5, 5, 5));
    EXPECT_THROW(checkClosedOriented(m), std::runtime_error);
  }
  {
    Mesh m = good;
    m.faces.push_back(m.faces[0]);  // a third face on three edges
    EXPECT_THROW(checkClosedOriented(m), std::runtime_error);
  }
}

TEST(Off, RoundTripAndTetrahedron) {
  const Mesh m = icosphere(2, 2.5, Vec3(1, 2, 3));
  saveOff(m, "mesh_test_roundtrip.off");
  const Mesh r = loadOff("mesh_test_roundtrip.off");
  ASSERT_EQ(r.numVertices(), m.numVertices());
  ASSERT_EQ(r.numFaces(), m.numFaces());
  for (int i = 0; i < m.numVertices(); ++i) EXPECT_EQ(r.vertices[i], m.vertices[i]);
  for (int i = 0; i < m.numFaces(); ++i) EXPECT_EQ(r.faces[i], m.faces[i]);

  const Mesh t = loadOff(writeFile("mesh_test_tetra.off", kTetra));
  EXPECT_EQ(t.numVertices(), 4);
  EXPECT_EQ(t.numFaces(), 4);
  EXPECT_NO_THROW(checkClosedOriented(t));
  // Counts on the header line are accepted too.
  const Mesh t2 = loadOff(writeFile("mesh_test_tetra2.off",
                                    "OFF 4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  EXPECT_EQ(t2.numFaces(), 4);
}

TEST(Off, ErrorsNameFileAndLine) {
  expectOffError("no_such_file.off", {"no_such_file.off", "cannot open"});
  expectOffError(writeFile("bad_header.off", "PLY\n4 4 6\n"), {"bad_header.off", "line 1", "OFF"});
  expectOffError(writeFile("bad_vertex.off", "OFF\n4 4 6\n0 0 0\n1 0 x\n"),
                 {"bad_vertex.off", "line 4", "vertex 1"});
  expectOffError(writeFile("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2 3\n"),
                 {"quad.off", "line 7", "triangles"});
  expectOffError(writeFile("bad_index.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 9\n"),
                 {"bad_index.off", "line 7", "index 9"});
  expectOffError(writeFile("short.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n"), {"short.off", "2 of 4 vertices"});
  // A comment line shifts the reported line number.
  expectOffError(writeFile("comment.off", "OFF\n# c\n4 4 6\n0 0 0\n1 0 0 7\n"),
                 {"comment.off", "line 5", "trailing"});
}
