#pragma once
// Scene files (TOML, read with toml11): the physics in dimensionless groups
// plus one resolution choice, and the lattice values derived from them. Every
// key is checked: an unknown key, a wrong type or a value out of range is an
// error naming the key (std::invalid_argument). See examples/ for the format.
#include <array>
#include <string>
#include <vector>

#include "boundary/box.hpp"
#include "coupling/kernels.hpp"
#include "lattice/fluid.hpp"
#include "membrane/elasticity.hpp"

namespace softpair::scene {

enum class Kind { Shear, Duct };
// [run] stop_when: end a run once its answer is decided (run/stop_rule.hpp).
enum class StopWhen { Never, LateralEquilibrium, PairDecided };

struct CapsuleSpec {
  membrane::LawKind law = membrane::LawKind::Skalak;
  double softness = 0;          // Ca (shear, paper eq. 6) or La (duct, eq. 7)
  double kappa_alpha = 2;       // reduced dilation modulus (Skalak only)
  double kappa_b = 0;           // reduced bending modulus kb/(ks a^2)
  // Reduced volume modulus kV a / ks of the penalty E = kV (V - V0)^2 / (2 V0)
  // (membrane/volume.hpp). 0 (the default, as the paper): none. The IB lets
  // a capsule lose volume slowly (pitfalls.md); the penalty holds it.
  double kappa_v = 0;
  int faces = 1280;             // 20 * 4^k
  std::array<double, 3> position{0, 0, 0};  // centre, in units of a, from the box centre
};

struct Scene {
  std::string name;
  Kind kind = Kind::Shear;
  double reynolds = 0;                 // Re_p (shear, eq. 4) or Re_c (duct, eq. 5)
  std::string reference_length = "h";  // duct: Re_c = U_max l / nu with l = "h" or "w"
  std::array<double, 3> box{10, 10, 10};  // edge lengths in units of a (duct: L, 2w, 2h)
  double a = 8;                        // capsule radius in lattice spacings
  lattice::FluidParams fluid{};        // tau, collision, precision
  coupling::Kernel kernel = coupling::Kernel::ThreePoint;
  double max_mach = 0;                 // [numerics] max_mach: tau lowered to keep Ma <= this (0 = off)
  bool wall_repulsion = false;         // [numerics] wall_repulsion: vertex-wall repulsion (off, as in the paper)
  // [numerics] hydrodynamic_radius_correction = delta (lattice spacings, 0 =
  // off, as in the paper): meshes are built at radius a - delta, so that a
  // capsule whose IB interface widens it by delta has the nominal hydrodynamic
  // radius a. Everything derived from a (Ca, La, kappa_b, Re, positions, box)
  // stays defined on the nominal a. See meshRadius().
  double radius_correction = 0;
  // [numerics] symmetry = "y": simulate the half y >= 0 of a scene that is
  // mirror-symmetric about the plane y = 0 (every capsule centred on it),
  // with a symmetry face there (and, across a periodic y, at y = L_y/2 too).
  bool symmetry_y = false;
  // [numerics] inverted_elements = "fail" (default) | "count": whether a run
  // ends at a membrane element turned over against its neighbours, or goes
  // on and counts them in its series (membrane::CapsuleParams::Inversion).
  bool count_inverted_elements = false;
  std::vector<CapsuleSpec> capsules;
  double run_length = 1;    // strain gamma_dot t (shear) or advection times t/t_ad (duct)
  long run_steps = 0;       // [run] steps: the run length in lattice steps instead (0 = not given)
  double output_every = 0.1;  // in the same unit
  double snapshot_every = 0;  // field + mesh snapshots (fields.h5, fields.xmf); 0 = none
  double mesh_every = 0;      // capsule surfaces only, into series.h5 /meshes (small; Fig. 6's outlines); 0 = none
  StopWhen stop_when = StopWhen::Never;
  double stop_window = 50;    // lateral_equilibrium: settled for this long (scene time unit)
  double stop_speed = 1e-4;   // ... with the lateral speed at most this (a per scene time unit)
  // pair_decided (two capsules in a duct, analysis/pair_trajectory.hpp): a
  // pair has scattered once its nearest-image axial distance reaches this (a);
  // it is a stable capture once dx and both z have changed by at most
  // stop_speed (a per t_ad) for stop_window.
  double stop_scatter_distance = 10;
  // A pair settled (or bounded at the end) farther apart than this (units of
  // h) is scattered, frozen apart, not captured (pair_trajectory.hpp).
  double interaction_range_h = 2;
  std::string source;       // the scene text as read, for provenance
  // The radius the capsule meshes are built at: a - radius_correction.
  double meshRadius() const { return a - radius_correction; }
};

// Parses scene text; `overrides` are "section.key=value" or
// "capsule.N.key=value" (value in TOML syntax) applied before checking.
Scene parseScene(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {});
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// Lattice values and indicators derived from a scene.
struct Derived {
  std::array<long, 3> nodes{0, 0, 0};    // the scene's whole box (what Re, h, w refer to)
  std::array<long, 3> lattice{0, 0, 0};  // the nodes simulated (half of y with symmetry_y)
  // Lattice coordinates of the scene's origin (the box centre), from which
  // positions in units of a are measured: on the symmetry face with symmetry_y.
  std::array<double, 3> centre{0, 0, 0};
  double nu = 0;
  double gamma_dot = 0, wall_speed = 0;  // shear
  double body_force = 0, u_max = 0;      // duct (u_max also for shear: the wall speed)
  double mach = 0;
  double time_unit_steps = 0;  // lattice steps per unit of scene time (1/gamma_dot or t_ad)
  long total_steps = 0, output_steps = 0;
  long snapshot_outputs = 0;  // a snapshot every this many outputs (0 = none)
  long mesh_outputs = 0;      // the capsule surfaces every this many outputs (0 = none)
  std::vector<double> kappa_s, kappa_b, kappa_v;  // per capsule, lattice units
  std::vector<double> mesh_edge;         // mean edge length per capsule, lattice spacings
  double memory_bytes = 0;
  std::vector<std::string> warnings;
  double latticeNodes() const { return double(lattice[0]) * double(lattice[1]) * double(lattice[2]); }
  std::string describe(const Scene& s) const;  // multi-line, for `softpair check`
};

// Throws std::invalid_argument naming the key and the limit for a scene the
// method cannot do (documented thresholds in the README).
Derived derive(const Scene& s);

// The simulated box: walls in z (shear, moving) or y and z (duct), periodic
// elsewhere; with symmetry_y the low y face (and, on a periodic y, the high
// one) is a symmetry face.
boundary::Box latticeBox(const Scene& s, const Derived& d);

}  // namespace softpair::scene
