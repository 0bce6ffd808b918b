#pragma once
// Immersed-boundary coupling between a lattice and Lagrangian points (membrane
// vertices): velocity interpolation and force spreading with one kernel.
// Positions are in lattice units with fluid node (i, j, k) at (i, j, k); walls
// sit at -1/2 and n - 1/2 on wall axes. Points may carry unwrapped coordinates
// on periodic axes (indices are wrapped, positions are not).
//
// Next to a wall, stencil nodes beyond it are not fluid: interpolation gives
// them the wall's velocity (no-slip continued), spreading drops their share
// (reported by spread(), so a scene can check it stays zero). Capsules in the
// paper's scenes stay more than a kernel half-width from the walls.
//
// Across a symmetry face the box is half of a mirror-symmetric flow and the
// meshes stay whole (membrane forces need the whole surface): a stencil node
// beyond the plane is the mirror image of a fluid node. Interpolation reads
// that node with the normal velocity component negated; spreading drops the
// share beyond the plane, so that every fluid node gets exactly the force it
// gets in the full box (its mirror twin gets the same from the mirror half
// of the mesh). Folding that share onto the image as well would count it
// twice, unless the mirror half is not spread at all: a mesh that goes by
// halves (membrane/mirror.hpp) spreads its kept half with `fold` instead.
#include <array>
#include <cstdint>
#include <vector>

#include "boundary/box.hpp"
#include "coupling/kernels.hpp"
#include "lattice/fluid.hpp"

namespace softpair::coupling {

using Vec3 = std::array<double, 3>;

// One axis of a point's stencil: up to 4 node indices and weights, and for a
// node outside the fluid on a non-periodic axis, which face it lies beyond.
// Packed (80 bytes, was 136): the interpolation reads every point's stencil
// again after the fluid step has evicted it, and at the paper's box most of
// its time went into those cache misses (perf, session 16). Node indices fit
// 32 bits (fillAxisStencil refuses positions beyond 2^30).
struct AxisStencil {
  std::int8_t count = 0;
  std::int8_t beyond_wall[4];  // 0: fluid node; -1: beyond the low wall; +1: beyond the high wall
  std::int8_t mirror[4];       // 0: fluid node; -1/+1: beyond the low/high symmetry face (index: its image)
  std::int32_t raw[4];         // unwrapped node index
  std::int32_t index[4];       // wrapped on periodic axes; the mirror node beyond a symmetry face
  double weight[4];
  // The node's index in a node box (stencilBox): unwrapped, or the image.
  long boxIndex(int n) const { return mirror[n] ? index[n] : raw[n]; }
};

AxisStencil axisStencil(Kernel k, double position, long nodes, boundary::FaceKind low, boundary::FaceKind high);
// The same, written into `s` (no copy of the stencil per axis and point).
void fillAxisStencil(AxisStencil& s, Kernel k, double position, long nodes, boundary::FaceKind low,
                     boundary::FaceKind high);
// Periodic, or bounce-back walls at both ends.
AxisStencil axisStencil(Kernel k, double position, long nodes, bool periodic);

// A point's stencil on the three axes; near_face: some node lies beyond a
// wall or a symmetry face.
struct PointStencil {
  AxisStencil a[3];
  bool near_face = false;
  // Finer: some node beyond a wall; an axis partly across a symmetry face;
  // the axes wholly across one (bit a). In the half box half the mesh lies
  // wholly across the plane: its spread is all dropped and its interpolation
  // is a plain stencil sum with the normal component negated.
  bool wall = false, partly_mirrored = false;
  unsigned mirrored = 0;
};
// The stencils of a set of points. A time step spreads at X(t) and, after the
// fluid step, interpolates at the same X(t): computed once, used by both.
using Stencils = std::vector<PointStencil>;

// An index box of lattice nodes (unwrapped on periodic axes).
struct NodeBox {
  std::array<long, 3> lo{0, 0, 0}, size{0, 0, 0};
  std::size_t index(long i, long j, long k) const {
    return std::size_t(((k - lo[2]) * size[1] + (j - lo[1])) * size[0] + (i - lo[0]));
  }
};

class ImmersedBoundary {
 public:
  ImmersedBoundary(const boundary::Box& box, Kernel kernel) : box_(box), kernel_(kernel) {}
  Kernel kernel() const { return kernel_; }

  // U[p] = sum over stencil nodes of u(node) * weight (the fluid's velocity
  // includes the half-force term of the force field it holds). The fluid
  // velocity is fetched once for the box around all stencils, then summed
  // per point in parallel (each point on its own: thread-count independent).
  void interpolate(const lattice::Fluid& fluid, const std::vector<Vec3>& points, std::vector<Vec3>& U) const;
  // The same with caller-owned scratch (thread-safe: one scratch per thread).
  struct Scratch {
    std::vector<Vec3> velocities;
    std::vector<char> needed;
  };
  void interpolate(const lattice::Fluid& fluid, const std::vector<Vec3>& points, std::vector<Vec3>& U,
                   Scratch& scratch) const;
  // The same from the points' stencils (stencils() of the positions wanted).
  // `box`, if given, is their node box as spreadToBuffer() of the same
  // stencils returned it (saves finding it again).
  void interpolate(const lattice::Fluid& fluid, const Stencils& stencils, std::vector<Vec3>& U,
                   Scratch& scratch, const NodeBox* box = nullptr) const;

  // The points' stencils; throws if a position is not finite.
  void stencils(const std::vector<Vec3>& points, Stencils& out) const;

  // Adds F[p] * weight to the fluid's force field at every stencil node: the
  // points are summed in order into a box buffer, which is then added to the
  // field (deterministic). Returns the force dropped beyond walls.
  // `written`, if given, receives the node box that was written.
  Vec3 spread(lattice::Fluid& fluid, const std::vector<Vec3>& points, const std::vector<Vec3>& F,
              NodeBox* written = nullptr) const;
  // The first half of spread(): the force density on the points' node box,
  // summed in point order into `buffer` (thread-safe: no shared scratch).
  // Adds the force dropped beyond walls to `dropped`.
  NodeBox spreadToBuffer(const std::vector<Vec3>& points, const std::vector<Vec3>& F, std::vector<Vec3>& buffer,
                         Vec3& dropped) const;
  // The same from the points' stencils. With `fold` (one flag per point), a
  // flagged point also puts the share beyond a symmetry face on the image
  // node, mirrored: the share its mirror twin, which is then not spread,
  // would put there (a mirrored mesh spreads its kept half only; a point on
  // the plane is its own twin and is not flagged).
  NodeBox spreadToBuffer(const Stencils& stencils, const std::vector<Vec3>& F, std::vector<Vec3>& buffer,
                         Vec3& dropped, const std::vector<char>* fold = nullptr) const;

 private:
  // The node box around all stencils: fluid nodes only on non-periodic axes,
  // the images of nodes beyond a symmetry face included.
  NodeBox stencilBox(const Stencils& stencils) const;

  boundary::Box box_;
  Kernel kernel_;
  mutable std::vector<Vec3> buffer_;  // box velocities / forces (scratch)
  mutable std::vector<char> needed_;  // box nodes some stencil uses (scratch)
};

}  // namespace softpair::coupling
