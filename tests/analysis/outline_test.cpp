// Plane sections of triangulated surfaces (lib/analysis/outline.hpp).
#include "analysis/outline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "membrane/mesh.hpp"

using namespace softpair::analysis;

TEST(Outline, MidPlaneOfASphereIsItsGreatCircle) {
  // icosphere of radius 2 around (1, 5, -3), 5120 faces: cut at y = 5
  const auto m = softpair::membrane::icosphere(4, 2.0, softpair::membrane::Vec3(1, 5, -3));
  std::vector<std::array<double, 3>> x;
  for (const auto& p : m.vertices) x.push_back({p[0], p[1], p[2]});
  std::vector<std::array<int, 3>> f(m.faces.begin(), m.faces.end());
  const auto seg = planeSection(x, f, 1, 5.0);
  ASSERT_GT(seg.size(), 50u);
  double length = 0;
  for (const auto& s : seg) {
    for (const auto& p : {s.a, s.b}) EXPECT_NEAR(std::hypot(p[0] - 1, p[1] + 3), 2.0, 0.01);  // chords of the sphere
    length += std::hypot(s.b[0] - s.a[0], s.b[1] - s.a[1]);
  }
  EXPECT_NEAR(length, 2 * 3.141592653589793 * 2.0, 0.01 * 4 * 3.141592653589793);  // the circumference to 1 %
  // a plane that misses the surface cuts nothing
  EXPECT_TRUE(planeSection(x, f, 1, 8.0).empty());
  EXPECT_THROW(planeSection(x, f, 3, 0.0), std::invalid_argument);
}
