#pragma once
// The fluid box: its size in lattice nodes and, per axis, either periodic or
// bounded by two half-way bounce-back walls (each resting or moving in its own
// plane). A wall sits half a spacing outside the last fluid node, so an axis of
// n fluid nodes has walls at -0.5 and n-0.5 in node coordinates.
#include <array>
#include <string>

namespace softpair::boundary {

enum class AxisKind { Periodic, Walls };

struct Axis {
  AxisKind kind = AxisKind::Periodic;
  // Wall velocities in lattice units (Δx/Δt) at the low and high end; only the
  // components tangential to the wall are meaningful (checked by validate()).
  std::array<double, 3> low_wall_velocity{0, 0, 0};
  std::array<double, 3> high_wall_velocity{0, 0, 0};
};

struct Box {
  std::array<long, 3> nodes{1, 1, 1};  // fluid nodes per axis
  std::array<Axis, 3> axes{};

  long fluidNodes() const { return nodes[0] * nodes[1] * nodes[2]; }
  // Throws std::invalid_argument naming the offending axis or value.
  void validate() const;
};

// A periodic box (no walls), as used by the benchmark and Taylor-Green tests.
Box periodicBox(long nx, long ny, long nz);
// A duct along x with resting walls in y and z (paper §3.2, §4).
Box ductBox(long nx, long ny, long nz);

const char* axisName(int axis);

}  // namespace softpair::boundary
