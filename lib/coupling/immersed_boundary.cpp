#include "coupling/immersed_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace softpair::coupling {

using boundary::FaceKind;

namespace {
// The stencil's x rows are runs of consecutive box nodes, each node read as
// it is (or, on y/z axes wholly across a symmetry face, from its image row):
// no wall node, no axis partly across a face, x not mirrored.
bool plainRows(const PointStencil& s) { return !s.wall && !s.partly_mirrored && !(s.mirrored & 1u); }
}  // namespace

AxisStencil axisStencil(Kernel k, double position, long nodes, bool periodic) {
  return periodic ? axisStencil(k, position, nodes, FaceKind::Periodic, FaceKind::Periodic)
                  : axisStencil(k, position, nodes, FaceKind::BounceBack, FaceKind::BounceBack);
}

AxisStencil axisStencil(Kernel k, double position, long nodes, FaceKind low, FaceKind high) {
  AxisStencil s;
  fillAxisStencil(s, k, position, nodes, low, high);
  return s;
}

void fillAxisStencil(AxisStencil& s, Kernel k, double position, long nodes, FaceKind low, FaceKind high) {
  if (!std::isfinite(position)) throw std::runtime_error("IB stencil: position is not finite");
  // Node indices are stored in 32 bits (AxisStencil).
  if (std::fabs(position) > 1073741824.0) throw std::runtime_error("IB stencil: position beyond 2^30 lattice spacings");
  const bool periodic = low == FaceKind::Periodic;
  s.count = 0;
  const double R = supportRadius(k);
  // The nodes in (position - R, position + R]: always 2R of them (phi(r) = 0
  // at |r| = R). `last` follows from `first`, not from floor(position + R):
  // position - R and position + R round apart where they cross a power of two
  // (7.5 - 1 ulp: 6 - 1 ulp is exact, 9 - 1 ulp rounds to 9), which would give
  // 2R + 1 nodes, one past the weights and the arrays.
  const long first = long(std::floor(position - R)) + 1;
  const long last = first + long(2 * R) - 1;
  // Periodic: one division for the first node, the others follow it (positions
  // may be unwrapped by many periods).
  long idx = periodic ? ((first % nodes) + nodes) % nodes : first;
  // The 3-point kernel (always 3 nodes here) with one root instead of three:
  // with d = position - (first + 1) in (-1/2, 1/2], phi3 gives the middle
  // node (1 + r)/3 and the outer ones (2 -+ 3d - r)/6, r = sqrt(1 - 3d^2)
  // (the same function; the outer weights are what its zeroth and first
  // moment conditions leave, Roma, Peskin & Berger 1999).
  double w3[3] = {0, 0, 0};
  if (k == Kernel::ThreePoint) {
    const double d = position - double(first + 1), r = std::sqrt(std::fmax(0.0, 1 - 3 * d * d));
    w3[0] = std::fmax(0.0, (2 - 3 * d - r) / 6);
    w3[1] = (1 + r) / 3;
    w3[2] = std::fmax(0.0, (2 + 3 * d - r) / 6);
    // Inside the box (or periodic, not wrapping) and no zero weight (d = ±1/2
    // exactly): the three nodes are filled directly, without the general
    // loop's per-node face tests (most points of every step).
    if (w3[0] != 0.0 && w3[2] != 0.0 && idx >= 0 && idx + 2 < nodes) {
      for (int n = 0; n < 3; ++n) {
        s.raw[n] = std::int32_t(first + n);
        s.index[n] = std::int32_t(idx + n);
        s.weight[n] = w3[n];
        s.beyond_wall[n] = 0;
        s.mirror[n] = 0;
      }
      s.count = 3;
      return;
    }
  }
  for (long i = first; i <= last; ++i, idx = (periodic && idx + 1 == nodes) ? 0 : idx + 1) {
    const double wgt = k == Kernel::ThreePoint ? w3[i - first] : phi(k, double(i) - position);
    if (wgt == 0.0) continue;
    int beyond = 0, mirror = 0;
    long index = idx;
    if (!periodic && (i < 0 || i >= nodes)) {
      const int side = i < 0 ? -1 : 1;
      if ((side < 0 ? low : high) == FaceKind::Symmetry) {
        mirror = side;
        index = side < 0 ? -1 - i : 2 * nodes - 1 - i;
        // A stencil reaching past the image of the opposite face (a box of
        // fewer nodes than the kernel is wide) has no defined image.
        if (index < 0 || index >= nodes) throw std::runtime_error("IB stencil: the box is narrower than the kernel across a symmetry face");
      } else {
        beyond = side;
      }
    }
    s.raw[s.count] = std::int32_t(i);
    s.index[s.count] = std::int32_t(index);
    s.weight[s.count] = wgt;
    s.beyond_wall[s.count] = std::int8_t(beyond);
    s.mirror[s.count] = std::int8_t(mirror);
    ++s.count;
  }
}

void ImmersedBoundary::stencils(const std::vector<Vec3>& points, Stencils& out) const {
  out.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    PointStencil& s = out[p];
    s.near_face = s.wall = s.partly_mirrored = false;
    s.mirrored = 0;
    for (int d = 0; d < 3; ++d) {
      fillAxisStencil(s.a[d], kernel_, points[p][d], box_.nodes[d], box_.kind(d, boundary::Low), box_.kind(d, boundary::High));
      int mirrored = 0;
      for (int i = 0; i < s.a[d].count; ++i) {
        s.wall |= s.a[d].beyond_wall[i] != 0;
        mirrored += s.a[d].mirror[i] != 0;
      }
      if (mirrored == s.a[d].count && mirrored > 0) s.mirrored |= 1u << d;
      else if (mirrored > 0) s.partly_mirrored = true;
    }
    s.near_face = s.wall || s.partly_mirrored || s.mirrored != 0;
  }
}

NodeBox ImmersedBoundary::stencilBox(const Stencils& st) const {
  NodeBox b;
  if (st.empty()) return b;
  for (int d = 0; d < 3; ++d) {
    long lo = st[0].a[d].raw[0], hi = st[0].a[d].raw[st[0].a[d].count - 1];
    for (const auto& s : st) {
      lo = std::min<long>(lo, s.a[d].raw[0]);
      hi = std::max<long>(hi, s.a[d].raw[s.a[d].count - 1]);
    }
    if (!box_.periodic(d)) {
      const long n = box_.nodes[d];
      // Images across symmetry faces: node -1 - i (low), 2n - 1 - i (high).
      const long lo_image = box_.kind(d, boundary::Low) == FaceKind::Symmetry && lo < 0 ? -1 - lo : lo;
      const long hi_image = box_.kind(d, boundary::High) == FaceKind::Symmetry && hi >= n ? 2 * n - 1 - hi : hi;
      hi = std::max(hi, lo_image);
      lo = std::min(lo, hi_image);
      lo = std::max(lo, 0L);
      hi = std::min(hi, n - 1);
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
                                   Scratch& scratch, const NodeBox* box) const {
  auto& buffer = scratch.velocities;
  auto& needed = scratch.needed;
  U.resize(st.size());
  if (st.empty()) return;
  const NodeBox nb = box ? *box : stencilBox(st);
  // Only the nodes of some stencil (a shell around the membrane, a fraction
  // of the box) need a velocity.
  needed.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), 0);
  for (const auto& s : st) {
    if (plainRows(s)) {  // a stencil row is a run of consecutive box nodes
      for (int k = 0; k < s.a[2].count; ++k)
        for (int j = 0; j < s.a[1].count; ++j)
          std::memset(&needed[nb.index(s.a[0].raw[0], s.a[1].boxIndex(j), s.a[2].boxIndex(k))], 1, std::size_t(s.a[0].count));
      continue;
    }
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i)
          if (!s.a[0].beyond_wall[i] && !s.a[1].beyond_wall[j] && !s.a[2].beyond_wall[k])
            needed[nb.index(s.a[0].boxIndex(i), s.a[1].boxIndex(j), s.a[2].boxIndex(k))] = 1;
  }
  fluid.velocityBox(nb.lo, nb.size, buffer, &needed);
  const long np = long(st.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const PointStencil& s = st[p];
    Vec3 u{0, 0, 0};
    // The plain sum also serves a stencil wholly across symmetry faces in y
    // or z (its rows are the image rows; the normal components are negated
    // once at the end: the same bits as negating every term, IEEE rounding
    // being symmetric).
    const bool plain = plainRows(s);
    if (plain && s.a[0].count == 3 && s.a[1].count == 3 && s.a[2].count == 3) {
      // The common 3 x 3 x 3 stencil, unrolled: the same products
      // (w_x w_y) w_z and the same order of sums as the general loop below.
      double wxy[3][3];
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) wxy[j][i] = s.a[0].weight[i] * s.a[1].weight[j];
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) {
          const Vec3* v = &buffer[nb.index(s.a[0].raw[0], s.a[1].boxIndex(j), s.a[2].boxIndex(k))];
          for (int i = 0; i < 3; ++i) {
            const double wgt = wxy[j][i] * s.a[2].weight[k];
            for (int d = 0; d < 3; ++d) u[d] += wgt * v[i][d];
          }
        }
      for (int d = 1; d < 3; ++d)
        if (s.mirrored & (1u << d)) u[d] = -u[d];
      U[p] = u;
      continue;
    }
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j) {
        if (plain) {
          const std::size_t row = nb.index(s.a[0].raw[0], s.a[1].boxIndex(j), s.a[2].boxIndex(k));
          for (int i = 0; i < s.a[0].count; ++i) {
            const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
            const Vec3& v = buffer[row + std::size_t(s.a[0].raw[i] - s.a[0].raw[0])];
            for (int d = 0; d < 3; ++d) u[d] += wgt * v[d];
          }
          continue;
        }
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          const int n[3] = {i, j, k};
          // A node beyond a wall takes that wall's velocity (no-slip
          // continued); one beyond a symmetry face is its image's velocity
          // mirrored (the normal component negated).
          int wall_axis = -1;
          for (int d = 0; d < 3; ++d)
            if (s.a[d].beyond_wall[n[d]] != 0) wall_axis = d;
          Vec3 v;
          if (wall_axis >= 0) {
            const int side = s.a[wall_axis].beyond_wall[n[wall_axis]] < 0 ? boundary::Low : boundary::High;
            v = box_.face(wall_axis, side).wall_velocity;
          } else {
            v = buffer[nb.index(s.a[0].boxIndex(i), s.a[1].boxIndex(j), s.a[2].boxIndex(k))];
            for (int d = 0; d < 3; ++d)
              if (s.a[d].mirror[n[d]] != 0) v[d] = -v[d];
          }
          for (int d = 0; d < 3; ++d) u[d] += wgt * v[d];
        }
      }
    if (plain)
      for (int d = 1; d < 3; ++d)
        if (s.mirrored & (1u << d)) u[d] = -u[d];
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
                                         Vec3& dropped, const std::vector<char>* fold) const {
  if (st.size() != F.size()) throw std::invalid_argument("spread: points and forces differ in number");
  if (fold && fold->size() != st.size()) throw std::invalid_argument("spread: one fold flag per point needed");
  const NodeBox nb = stencilBox(st);
  buffer.assign(std::size_t(nb.size[0] * nb.size[1] * nb.size[2]), Vec3{0, 0, 0});
  for (std::size_t p = 0; p < st.size(); ++p) {
    const PointStencil& s = st[p];
    const bool folded = fold && (*fold)[p];
    // Wholly across a symmetry face (and near no wall): every share is dropped.
    if (s.mirrored && !s.wall && !folded) continue;
    if (!s.near_face && s.a[0].count == 3 && s.a[1].count == 3 && s.a[2].count == 3) {
      // The common 3 x 3 x 3 stencil, unrolled (the same products and sums).
      double wxy[3][3];
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) wxy[j][i] = s.a[0].weight[i] * s.a[1].weight[j];
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) {
          Vec3* row = &buffer[nb.index(s.a[0].raw[0], s.a[1].raw[j], s.a[2].raw[k])];
          for (int i = 0; i < 3; ++i) {
            const double wgt = wxy[j][i] * s.a[2].weight[k];
            for (int d = 0; d < 3; ++d) row[i][d] += F[p][d] * wgt;
          }
        }
      continue;
    }
    if (!s.near_face) {  // a stencil row is a run of consecutive box nodes (the same sums, in order)
      for (int k = 0; k < s.a[2].count; ++k)
        for (int j = 0; j < s.a[1].count; ++j) {
          Vec3* row = &buffer[nb.index(s.a[0].raw[0], s.a[1].raw[j], s.a[2].raw[k])];
          for (int i = 0; i < s.a[0].count; ++i) {
            const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
            Vec3& b = row[s.a[0].raw[i] - s.a[0].raw[0]];
            for (int d = 0; d < 3; ++d) b[d] += F[p][d] * wgt;
          }
        }
      continue;
    }
    for (int k = 0; k < s.a[2].count; ++k)
      for (int j = 0; j < s.a[1].count; ++j)
        for (int i = 0; i < s.a[0].count; ++i) {
          const double wgt = s.a[0].weight[i] * s.a[1].weight[j] * s.a[2].weight[k];
          if (s.near_face) {
            if (s.a[0].beyond_wall[i] || s.a[1].beyond_wall[j] || s.a[2].beyond_wall[k]) {
              for (int d = 0; d < 3; ++d) dropped[d] += F[p][d] * wgt;
              continue;
            }
            // Beyond a symmetry face: the mirror half of the mesh puts this
            // share on the image node, or, for a folded point (the mesh's
            // mirror half is not spread), this point does, mirrored.
            const int n[3] = {i, j, k};
            if (s.a[0].mirror[i] || s.a[1].mirror[j] || s.a[2].mirror[k]) {
              if (!folded) continue;
              Vec3& b = buffer[nb.index(s.a[0].boxIndex(i), s.a[1].boxIndex(j), s.a[2].boxIndex(k))];
              for (int d = 0; d < 3; ++d) b[d] += (s.a[d].mirror[n[d]] ? -F[p][d] : F[p][d]) * wgt;
              continue;
            }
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
