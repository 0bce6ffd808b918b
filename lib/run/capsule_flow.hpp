#pragma once
// Capsules in a lattice-Boltzmann flow: the IB-LB-FE time step of the paper
// (§2.2). One step, in one direction (docs: shared design, "one time step"):
//   1. membrane forces at X(t) (elasticity, bending, optional volume penalty,
//      repulsion between different capsules),
//   2. spread them into the fluid's force field (cleared first),
//   3. collide and stream with Guo forcing,
//   4. interpolate u(t+1) at X(t) — it includes Guo's half-force term of the
//      force just spread, so the membrane does not lag a step —
//   5. advect X(t+1) = X(t) + u Δt.
// Failures stop the step with a message naming the capsule and the element or
// vertex: an inverted/degenerate element, a non-finite force, a vertex moving
// more than half a lattice spacing in one step.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/immersed_boundary.hpp"
#include "lattice/fluid.hpp"
#include "membrane/capsule.hpp"
#include "membrane/mesh.hpp"
#include "membrane/repulsion.hpp"

namespace softpair::run {

class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CapsuleFlowParams {
  coupling::Kernel kernel = coupling::Kernel::ThreePoint;
  // Repulsion between vertices of different capsules; strength <= 0 disables
  // it only when there is one capsule (with two or more a positive K is required).
  membrane::RepulsionParams repulsion{};
  // Optional vertex-wall repulsion on every walled axis of the box (same law,
  // membrane/repulsion.hpp); off by default, as in the paper.
  bool wall_repulsion = false;
  membrane::RepulsionParams wall{};
  double max_vertex_step = 0.5;  // lattice spacings per step before the run is stopped
  // External force on each capsule (total, lattice units; empty = none, else
  // one per capsule), shared among its vertices by their rest areas: a uniform
  // traction, which is what a translating Stokes sphere feels, so a stiff
  // capsule settles without being deformed by its own load. The fluid must
  // carry the opposite total as its uniform body force (counterForceDensity):
  // the total momentum then stays zero, the frame of the periodic-array drag
  // laws (Hasimoto 1959, Sangani & Acrivos 1982). The constructor checks it.
  std::vector<coupling::Vec3> capsule_force;
  // On a symmetry face of the box, a capsule whose mesh is mirror-symmetric
  // about the face's plane is computed by halves (membrane/mirror.hpp): half
  // the elements, and spread and interpolation at the kept half's vertices
  // only (the spread folds their shares beyond the plane onto the image
  // nodes). Round-off apart, the same as the whole mesh; off, for the
  // benchmark's comparison.
  bool mirror_meshes = true;
};

// The uniform fluid force density that balances the capsules' external forces
// over the nodes of `box` (every node is fluid: walls live in the halo).
lattice::Vec3 counterForceDensity(const std::vector<coupling::Vec3>& capsule_force, const boundary::Box& box);

class CapsuleFlow {
 public:
  // The fluid must have a force field (FluidParams::force_field).
  CapsuleFlow(std::unique_ptr<lattice::Fluid> fluid, std::vector<membrane::Capsule> capsules,
              const CapsuleFlowParams& params);

  void step();
  void run(long steps) {
    for (long s = 0; s < steps; ++s) step();
  }

  long time() const { return fluid_->time(); }
  const lattice::Fluid& fluid() const { return *fluid_; }
  lattice::Fluid& fluid() { return *fluid_; }
  const std::vector<membrane::Capsule>& capsules() const { return capsules_; }
  // Vertex positions of every capsule, to save or restore a checkpoint.
  std::vector<std::vector<membrane::Vec3>> positions() const;
  void setPositions(const std::vector<std::vector<membrane::Vec3>>& x);
  // Mean velocity of each capsule's vertices in the last step (lattice units).
  const std::vector<coupling::Vec3>& meanVelocity() const { return meanVelocity_; }
  // Membrane energies of the last step's forces, per capsule.
  const std::vector<membrane::CapsuleEnergies>& energies() const { return energies_; }
  // Inverted elements per capsule since the last resetInversions() (capsules
  // that count them, membrane::CapsuleParams::Inversion::Count): the most at
  // one step, and the number of steps with any.
  struct InversionTally {
    int most = 0;
    long steps = 0;
  };
  const std::vector<InversionTally>& inversions() const { return inversions_; }
  void resetInversions() { inversions_.assign(capsules_.size(), InversionTally{}); }
  // Capsules computed by halves on a symmetry plane (mirror_meshes).
  bool mirrored(std::size_t c) const { return capsules_[c].mirror() != nullptr; }
  // Force spread beyond walls in the last step (should stay zero).
  const coupling::Vec3& droppedForce() const { return dropped_; }

  // Wall-clock seconds spent in each phase since construction (for the
  // benchmark's cost split; a few clock reads per step).
  struct PhaseTimes {
    double membrane = 0, spread = 0, fluid = 0, interpolate = 0;
  };
  const PhaseTimes& phaseTimes() const { return times_; }

 private:
  bool capsulesMayTouch() const;

  std::vector<membrane::WallPlane> walls_;  // empty unless wall repulsion is on
  std::unique_ptr<lattice::Fluid> fluid_;
  std::vector<membrane::Capsule> capsules_;
  CapsuleFlowParams params_;
  coupling::ImmersedBoundary ib_;
  std::vector<membrane::CapsuleEnergies> energies_;
  std::vector<InversionTally> inversions_;
  std::vector<std::vector<membrane::Vec3>> externalForce_;  // per capsule and vertex (empty: none)
  std::vector<coupling::Vec3> meanVelocity_;
  coupling::Vec3 dropped_{0, 0, 0};
  PhaseTimes times_{};
  std::vector<coupling::NodeBox> written_;  // force-field boxes of the last spread
  std::vector<std::vector<coupling::Vec3>> spreadBuffers_;  // per capsule
  std::vector<coupling::ImmersedBoundary::Scratch> interpScratch_;  // per capsule
  std::vector<coupling::Stencils> stencils_;  // per capsule: this step's stencils at X(t)
  bool field_clean_ = false;                // the whole field has been cleared once
  // Per mirrored capsule: its kept vertices (the coupling's points) and
  // whether each is off the plane (its spread folds; membrane/mirror.hpp).
  std::vector<std::vector<int>> kept_;
  std::vector<std::vector<char>> fold_;
  // scratch
  std::vector<std::vector<membrane::Vec3>> forces_;
  struct CouplingScratch {
    std::vector<coupling::Vec3> points, forces, velocities;
  };
  std::vector<CouplingScratch> coupling_;  // per capsule
};

}  // namespace softpair::run
