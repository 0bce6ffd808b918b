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
  const long last = long(std::floor(position + R));
  // Periodic: one division for the first node, the others follow it (positions
  // may be unwrapped by many periods).
  long idx = periodic ? ((first % nodes) + nodes) % nodes : first;
  for (long i = first; i <= last; ++i, idx = (periodic && idx + 1 == nodes) ? 0 : idx + 1) {
    const double wgt = phi(k, double(i) - position);
    if (wgt == 0.0) continue;
    int beyond = 0;
    if (!periodic) beyond = i < 0 ? -1 : i >= nodes ? 1 : 0;
    s.raw[s.count] = i;
    s.index[s.count] = idx;
    s.weight[s.count] = wgt;
    s.beyond_wall[s.count] = beyond;
    ++s.count;
  }
  return s;
}

void ImmersedBoundary::stencils(const std::vector<Vec3>& points, Stencils& out) const {
  out.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    PointStencil& s = out[p];
    s.near_wall = false;
    for (int d = 0; d < 3; ++d) {
      s.a[d] = axisStencil(kernel_, points[p][d], box_.nodes[d], box_.axes[d].kind == boundary::AxisKind::Periodic);
      for (int i = 0; i < s.a[d].count; ++i) s.near_wall |= s.a[d].beyond_wall[i] != 0;
    }
  }
}

NodeBox ImmersedBoundary::stencilBox(const Stencils& st) const {
  NodeBox b;
  if (st.empty()) return b;
  for (int d = 0; d < 3; ++d) {
    long lo = st[0].a[d].raw[0], hi = st[0].a[d].raw[st[0].a[d].count - 1];
    for (const auto& s : st) {
      lo = std::min(lo, s.a[d].raw[0]);
      hi = std::max(hi, s.a[d].raw[s.a[d].count - 1]);
    }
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
  Stencils st;
  stencils(points, st);
  interpolate(fluid, st, U, scratch);
}

void ImmersedBoundary::interpolate(const lattice::Fluid& fluid, const Stencils& st, std::vector<Vec3>& U,
                                   Scratch& scratch) const {
  auto& buffer = scratch.velocities;
  auto& needed = scratch.needed;
  U.assign(st.size(), Vec3{0, 0, 0});
  if (st.empty()) return;
  const NodeBox nb = stencilBox(st);
  // Only the nodes of some stencil (a shell around the membrane, a fraction
  // of the box) need a velocity.
  needed.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), 0);
  for (const auto& s : st)
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i)
          if (!s.a[0].beyond_wall[i] && !s.a[1].beyond_wall[j] && !s.a[2].beyond_wall[k])
            needed[nb.index(s.a[0].raw[i], s.a[1].raw[j], s.a[2].raw[k])] = 1;
  fluid.velocityBox(nb.lo, nb.size, buffer, &needed);
  const long np = long(st.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const PointStencil& s = st[p];
    Vec3 u{0, 0, 0};
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j) {
        const std::size_t row = nb.index(s.a[0].raw[0], s.a[1].raw[j], s.a[2].raw[k]);
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          // A node beyond a wall takes that wall's velocity (no-slip continued).
          const int side[3] = {s.a[0].beyond_wall[i], s.a[1].beyond_wall[j], s.a[2].beyond_wall[k]};
          int wall_axis = -1;
          if (s.near_wall)
            for (int d = 0; d < 3; ++d)
              if (side[d] != 0) wall_axis = d;
          Vec3 v;
          if (wall_axis < 0) {
            v = buffer[row + std::size_t(s.a[0].raw[i] - s.a[0].raw[0])];
          } else {
            const auto& ax = box_.axes[wall_axis];
            v = side[wall_axis] < 0 ? ax.low_wall_velocity : ax.high_wall_velocity;
          }
          for (int d = 0; d < 3; ++d) u[d] += wgt * v[d];
        }
      }
    U[p] = u;
  }
}

NodeBox ImmersedBoundary::spreadToBuffer(const std::vector<Vec3>& points, const std::vector<Vec3>& F,
                                         std::vector<Vec3>& buffer, Vec3& dropped) const {
  Stencils st;
  stencils(points, st);
  return spreadToBuffer(st, F, buffer, dropped);
}

NodeBox ImmersedBoundary::spreadToBuffer(const Stencils& st, const std::vector<Vec3>& F, std::vector<Vec3>& buffer,
                                         Vec3& dropped) const {
  if (st.size() != F.size()) throw std::invalid_argument("spread: points and forces differ in number");
  const NodeBox nb = stencilBox(st);
  buffer.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), Vec3{0, 0, 0});
  for (std::size_t p = 0; p < st.size(); ++p) {
    const PointStencil& s = st[p];
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          if (s.near_wall && (s.a[0].beyond_wall[i] || s.a[1].beyond_wall[j] || s.a[2].beyond_wall[k])) {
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
