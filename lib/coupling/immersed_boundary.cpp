#include "coupling/immersed_boundary.hpp"

#include <cmath>
#include <stdexcept>

namespace softpair::coupling {

AxisStencil axisStencil(Kernel k, double position, long nodes, bool periodic) {
  if (!std::isfinite(position)) throw std::runtime_error("IB stencil: position is not finite");
  AxisStencil s;
  const double R = supportRadius(k);
  const long first = long(std::floor(position - R)) + 1;  // phi(r) = 0 at |r| = R
  for (long i = first; i <= long(std::floor(position + R)); ++i) {
    const double wgt = phi(k, double(i) - position);
    if (wgt == 0.0) continue;
    long idx = i;
    int beyond = 0;
    if (periodic) {
      idx = ((i % nodes) + nodes) % nodes;
    } else if (i < 0) {
      beyond = -1;
    } else if (i >= nodes) {
      beyond = 1;
    }
    s.index[s.count] = idx;
    s.weight[s.count] = wgt;
    s.beyond_wall[s.count] = beyond;
    ++s.count;
  }
  return s;
}

namespace {
struct PointStencil {
  AxisStencil a[3];
};
}  // namespace

static PointStencil stencilOf(const boundary::Box& box, Kernel k, const Vec3& x) {
  PointStencil s;
  for (int d = 0; d < 3; ++d)
    s.a[d] = axisStencil(k, x[d], box.nodes[d], box.axes[d].kind == boundary::AxisKind::Periodic);
  return s;
}

void ImmersedBoundary::interpolate(const lattice::Fluid& fluid, const std::vector<Vec3>& points,
                                   std::vector<Vec3>& U) const {
  U.assign(points.size(), Vec3{0, 0, 0});
  for (std::size_t p = 0; p < points.size(); ++p) {
    const PointStencil s = stencilOf(box_, kernel_, points[p]);
    Vec3 u{0, 0, 0};
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          const int side[3] = {s.a[0].beyond_wall[i], s.a[1].beyond_wall[j], s.a[2].beyond_wall[k]};
          Vec3 v;
          int wall_axis = -1;
          for (int d = 0; d < 3; ++d)
            if (side[d] != 0) wall_axis = d;
          if (wall_axis < 0) {
            v = fluid.velocity(s.a[0].index[i], s.a[1].index[j], s.a[2].index[k]);
          } else {
            const auto& ax = box_.axes[wall_axis];
            v = side[wall_axis] < 0 ? ax.low_wall_velocity : ax.high_wall_velocity;
          }
          for (int d = 0; d < 3; ++d) u[d] += wgt * v[d];
        }
    U[p] = u;
  }
}

Vec3 ImmersedBoundary::spread(lattice::Fluid& fluid, const std::vector<Vec3>& points, const std::vector<Vec3>& F) const {
  if (points.size() != F.size()) throw std::invalid_argument("spread: points and forces differ in number");
  Vec3 dropped{0, 0, 0};
  for (std::size_t p = 0; p < points.size(); ++p) {
    const PointStencil s = stencilOf(box_, kernel_, points[p]);
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          const Vec3 f{F[p][0] * wgt, F[p][1] * wgt, F[p][2] * wgt};
          if (s.a[0].beyond_wall[i] || s.a[1].beyond_wall[j] || s.a[2].beyond_wall[k]) {
            for (int d = 0; d < 3; ++d) dropped[d] += f[d];
            continue;
          }
          fluid.addForce(s.a[0].index[i], s.a[1].index[j], s.a[2].index[k], f);
        }
  }
  return dropped;
}

}  // namespace softpair::coupling
