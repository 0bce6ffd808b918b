#include "analysis/shear_pair.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softpair::analysis {

std::string name(PairOutcome o) {
  switch (o) {
    case PairOutcome::Passing: return "passing";
    case PairOutcome::Reversing: return "reversing";
    default: return "undecided";
  }
}

PairAnalysis analysePair(const PairTrajectory& t) {
  const std::size_t n = t.strain.size();
  for (int k = 0; k < 2; ++k)
    if (t.x[k].size() != n || t.z[k].size() != n) throw std::invalid_argument("analysePair: series of unequal length");
  if (n < 2) throw std::invalid_argument("analysePair: fewer than two samples");
  auto dx = [&](std::size_t i) { return t.x[1][i] - t.x[0][i]; };
  auto dz = [&](std::size_t i) { return t.z[1][i] - t.z[0][i]; };
  const double dx0 = dx(0);
  if (dx0 == 0) throw std::invalid_argument("analysePair: the capsules start level along the flow");
  // The window closes when |dx| first reaches half the box (the periodic image
  // is then the nearer partner) or, for a start already farther apart than
  // that, its own starting distance again.
  std::size_t end = n - 1;
  if (t.box_x > 0) {
    const double limit = std::max(0.5 * t.box_x, std::fabs(dx0));
    for (std::size_t i = 1; i < n; ++i)
      if (std::fabs(dx(i)) >= limit) {
        end = i;
        break;
      }
  }
  PairAnalysis r;
  r.window_end = t.strain[end];
  r.final_dx = dx(end);
  r.final_dz = dz(end);
  r.min_abs_dx = std::fabs(dx0);
  bool crossed = false, reopened = false;
  std::size_t imin = 0;
  for (std::size_t i = 0; i <= end; ++i) {
    const double d = dx(i);
    if (d * dx0 < 0) crossed = true;
    if (std::fabs(d) < r.min_abs_dx) {
      r.min_abs_dx = std::fabs(d);
      imin = i;
    }
    // Turned round: |dx| has recovered at least half of the approach.
    if (imin > 0 && i > imin && std::fabs(d) >= r.min_abs_dx + 0.5 * (std::fabs(dx0) - r.min_abs_dx)) reopened = true;
    if (dz(i) * dz(0) < 0) r.swapped = true;
    for (int k = 0; k < 2; ++k) r.max_abs_z = std::max(r.max_abs_z, std::fabs(t.z[k][i]));
  }
  r.strain_at_min = t.strain[imin];
  r.outcome = crossed ? PairOutcome::Passing : reopened ? PairOutcome::Reversing : PairOutcome::Undecided;
  return r;
}

}  // namespace softpair::analysis
