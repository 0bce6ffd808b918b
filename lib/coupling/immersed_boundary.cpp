#include "coupling/immersed_boundary.hpp"

#include <algorithm>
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
    s.raw[s.count] = i;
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

NodeBox ImmersedBoundary::stencilBox(const std::vector<Vec3>& points) const {
  NodeBox b;
  if (points.empty()) return b;
  const double R = supportRadius(kernel_);
  for (int d = 0; d < 3; ++d) {
    double mn = points[0][d], mx = points[0][d];
    for (const auto& p : points) {
      mn = std::min(mn, p[d]);
      mx = std::max(mx, p[d]);
    }
    if (!std::isfinite(mn) || !std::isfinite(mx)) throw std::runtime_error("IB: a point position is not finite");
    long lo = long(std::floor(mn - R)) + 1, hi = long(std::floor(mx + R));
    if (box_.axes[d].kind == boundary::AxisKind::Walls) {
      lo = std::max(lo, 0L);
      hi = std::min(hi, box_.nodes[d] - 1);
    }
    b.lo[d] = lo;
    b.size[d] = std::max(0L, hi - lo + 1);
  }
  return b;
}

void ImmersedBoundary::interpolate(const lattice::Fluid& fluid, const std::vector<Vec3>& points,
                                   std::vector<Vec3>& U) const {
  Scratch scratch{std::move(buffer_), std::move(needed_)};
  interpolate(fluid, points, U, scratch);
  buffer_ = std::move(scratch.velocities);
  needed_ = std::move(scratch.needed);
}

void ImmersedBoundary::interpolate(const lattice::Fluid& fluid, const std::vector<Vec3>& points, std::vector<Vec3>& U,
                                   Scratch& scratch) const {
  auto& buffer_ = scratch.velocities;
  auto& needed_ = scratch.needed;
  U.assign(points.size(), Vec3{0, 0, 0});
  if (points.empty()) return;
  const NodeBox nb = stencilBox(points);
  // Only the nodes of some stencil (a shell around the membrane, a fraction
  // of the box) need a velocity.
  needed_.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), 0);
  for (const auto& x : points) {
    const PointStencil s = stencilOf(box_, kernel_, x);
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i)
          if (!s.a[0].beyond_wall[i] && !s.a[1].beyond_wall[j] && !s.a[2].beyond_wall[k])
            needed_[nb.index(s.a[0].raw[i], s.a[1].raw[j], s.a[2].raw[k])] = 1;
  }
  fluid.velocityBox(nb.lo, nb.size, buffer_, &needed_);
  const long np = long(points.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const PointStencil s = stencilOf(box_, kernel_, points[p]);
    Vec3 u{0, 0, 0};
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          const int side[3] = {s.a[0].beyond_wall[i], s.a[1].beyond_wall[j], s.a[2].beyond_wall[k]};
          int wall_axis = -1;
          for (int d = 0; d < 3; ++d)
            if (side[d] != 0) wall_axis = d;
          Vec3 v;
          if (wall_axis < 0) {
            v = buffer_[nb.index(s.a[0].raw[i], s.a[1].raw[j], s.a[2].raw[k])];
          } else {
            const auto& ax = box_.axes[wall_axis];
            v = side[wall_axis] < 0 ? ax.low_wall_velocity : ax.high_wall_velocity;
          }
          for (int d = 0; d < 3; ++d) u[d] += wgt * v[d];
        }
    U[p] = u;
  }
}

NodeBox ImmersedBoundary::spreadToBuffer(const std::vector<Vec3>& points, const std::vector<Vec3>& F,
                                         std::vector<Vec3>& buffer, Vec3& dropped) const {
  if (points.size() != F.size()) throw std::invalid_argument("spread: points and forces differ in number");
  const NodeBox nb = stencilBox(points);
  buffer.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), Vec3{0, 0, 0});
  for (std::size_t p = 0; p < points.size(); ++p) {
    const PointStencil s = stencilOf(box_, kernel_, points[p]);
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          if (s.a[0].beyond_wall[i] || s.a[1].beyond_wall[j] || s.a[2].beyond_wall[k]) {
            for (int d = 0; d < 3; ++d) dropped[d] += F[p][d] * wgt;
            continue;
          }
          Vec3& b = buffer[nb.index(s.a[0].raw[i], s.a[1].raw[j], s.a[2].raw[k])];
          for (int d = 0; d < 3; ++d) b[d] += F[p][d] * wgt;
        }
  }
  return nb;
}

Vec3 ImmersedBoundary::spread(lattice::Fluid& fluid, const std::vector<Vec3>& points, const std::vector<Vec3>& F,
                              NodeBox* written) const {
  Vec3 dropped{0, 0, 0};
  if (points.empty()) return dropped;
  const NodeBox nb = spreadToBuffer(points, F, buffer_, dropped);
  fluid.addForceBox(nb.lo, nb.size, buffer_);
  if (written) *written = nb;
  return dropped;
}

}  // namespace softpair::coupling
