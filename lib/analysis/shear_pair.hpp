#pragma once
// A capsule pair in wall-bounded shear (paper §3.1, Fig. 2): classify the
// trajectory as passing or reversing and measure it. Pure functions on the
// centroid series, so they are unit-tested on synthetic trajectories.
#include <string>
#include <vector>

namespace softpair::analysis {

// Centroids in units of a from the box centre (x along the flow, z between the
// walls), unwrapped across the periodic x boundary.
struct PairTrajectory {
  std::vector<double> strain;  // gamma_dot t
  std::vector<double> x[2], z[2];
  double box_x = 0;  // periodic length along x, units of a
};

enum class PairOutcome { Passing, Reversing, Undecided };
std::string name(PairOutcome o);

struct PairAnalysis {
  PairOutcome outcome = PairOutcome::Undecided;
  double min_abs_dx = 0, strain_at_min = 0;  // closest approach along the flow
  double window_end = 0;      // strain where |dx| first reaches max(box_x/2, |dx(0)|) (images then are nearer) or the last sample
  double final_dx = 0, final_dz = 0;  // separations (capsule 1 - capsule 0) at window_end
  double max_abs_z = 0;       // largest lateral displacement |z| of either capsule in the window
  bool swapped = false;       // dz changed sign: the capsules swapped lateral sides
};

// dx = x1 - x0 keeps its sign in a reversing trajectory and changes it in a
// passing one. Passing: dx changes sign within the window. Reversing: it does
// not, and after the closest approach |dx| has recovered at least half of the
// approach (|dx| >= min + (|dx(0)| - min)/2). Otherwise (still approaching, or
// barely turned, when the data end) Undecided.
PairAnalysis analysePair(const PairTrajectory& t);

}  // namespace softpair::analysis
