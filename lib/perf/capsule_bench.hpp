#pragma once
// Cost of the capsules relative to the fluid (softpair bench --capsules N): the
// coupled step timed phase by phase on a duct with N capsules.
#include <string>

#include "boundary/box.hpp"
#include "lattice/fluid.hpp"

namespace softpair::perf {

struct CapsuleBenchConfig {
  boundary::Box box = boundary::ductBox(560, 160, 80);  // the paper's pair box (§4.1, conventions.md)
  lattice::FluidParams fluid;
  int capsules = 2;
  int subdivisions = 4;  // 5120 faces
  double radius = 16;    // a in lattice spacings
  int threads = 2;
  long steps = 20;
  // With `half`, the box is the half y >= centre of `box` with a symmetry
  // face at its low y face and the capsules centred on it (numerics.symmetry).
  bool half = false;
  // In the half box: the capsules computed by halves (run::CapsuleFlowParams::mirror_meshes).
  bool mirror = true;
  // The duct's flow at this Reynolds number Re_c = U_max h / nu (h = nz/2):
  // a body force and a matching initial profile, so that the capsules move and
  // deform and the fluid's populations are those of a run. 0: fluid at rest
  // (the bench before session 22). At rest, the membrane's round-off forces
  // leave velocities that decay into FP32 subnormals, and the fluid step slows
  // from 5.6 to 9.3 ms over 600 steps at the paper's box: a rest state
  // understates the coupling's share.
  double re_c = 10;
};

struct CapsuleBenchResult {
  long steps = 0;
  int vertices = 0;
  double fluid_ms = 0, membrane_ms = 0, spread_ms = 0, interpolate_ms = 0;  // per step
  double overhead_fraction = 0;  // (membrane + spread + interpolate) / fluid
  std::string toJson(const CapsuleBenchConfig& cfg) const;
};

CapsuleBenchResult runCapsuleBench(const CapsuleBenchConfig& cfg);

// The whole box against its half by symmetry, alternately in one run
// (`rounds` times each, so that the host's drifting bandwidth hits both):
// every round's result in order whole, half, whole, half, ... as JSON lines,
// then a summary line with the medians of the half/whole fluid-step and
// whole-step ratios.
std::string compareHalfBox(CapsuleBenchConfig cfg, int rounds);

// In the half box, the whole meshes against the meshes by halves, alternately
// in one run: every round's two results as JSON lines, then a summary line
// with the medians of the coupling shares and of the mirrored/whole coupling
// and coupled-step ratios.
std::string compareMirror(CapsuleBenchConfig cfg, int rounds);

}  // namespace softpair::perf
