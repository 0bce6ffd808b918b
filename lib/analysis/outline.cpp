#include "analysis/outline.hpp"

#include <stdexcept>

namespace softpair::analysis {

std::vector<Segment2> planeSection(const std::vector<std::array<double, 3>>& x,
                                   const std::vector<std::array<int, 3>>& faces, int axis, double value) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("planeSection: axis must be 0, 1 or 2");
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;  // the in-plane coordinates, in order
  std::vector<Segment2> out;
  for (const auto& f : faces) {
    for (int k : f)
      if (k < 0 || std::size_t(k) >= x.size()) throw std::invalid_argument("planeSection: face index outside the vertices");
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = x[std::size_t(f[std::size_t(i)])][std::size_t(axis)] - value;
    std::vector<std::array<double, 2>> pts;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const bool above_i = d[i] >= 0, above_j = d[j] >= 0;
      if (above_i == above_j) continue;
      const auto& p = x[std::size_t(f[std::size_t(i)])];
      const auto& q = x[std::size_t(f[std::size_t(j)])];
      const double s = d[i] / (d[i] - d[j]);
      pts.push_back({p[std::size_t(u)] + s * (q[std::size_t(u)] - p[std::size_t(u)]),
                     p[std::size_t(v)] + s * (q[std::size_t(v)] - p[std::size_t(v)])});
    }
    if (pts.size() == 2) out.push_back({pts[0], pts[1]});
  }
  return out;
}

}  // namespace softpair::analysis
