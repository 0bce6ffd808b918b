#include "analysis/pair_dynamics.hpp"

#include <cmath>
#include <stdexcept>

namespace softpair::analysis {

PairDynamics pairDynamics(const PairSeries& s, const PairCriteria& c, bool at_end, const PairDynamicsOptions& o) {
  PairDynamics d;
  d.c = classifyPair(s, c, at_end);
  // Only up to the scatter: beyond it the pair no longer interacts, and the
  // nearest image flips sign at L/2.
  std::size_t n = s.t.size();
  if (d.c.t_scatter >= 0)
    while (n > 1 && s.t[n - 1] > d.c.t_scatter) --n;
  Curve dx, zl;
  for (std::size_t i = 0; i < n; ++i) {
    dx.x.push_back(s.t[i]);
    dx.y.push_back(nearestImage(s.x_lead_a[i] - s.x_lag_a[i], c.box_length_a));
    zl.x.push_back(s.t[i]);
    zl.y.push_back(s.z_lead_h[i]);
  }
  // Equilibria: the settled window's means, else the last window's.
  d.settled = d.c.stability == PairStability::Stable;
  if (d.settled) {
    d.z_lead_eq_h = d.c.z_lead_eq_h, d.z_lag_eq_h = d.c.z_lag_eq_h, d.dx_eq_a = d.c.dx_eq_a;
  } else {
    double sl = 0, sg = 0, sd = 0, m = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (s.t[i] >= s.t[n - 1] - c.settle_window) sl += s.z_lead_h[i], sg += s.z_lag_h[i], sd += dx.y[i], ++m;
    d.z_lead_eq_h = sl / m, d.z_lag_eq_h = sg / m, d.dx_eq_a = sd / m;
  }
  if (n >= 3) {
    const auto ex = findExtrema(dx, o.min_swing_a);
    std::vector<Extremum> after;
    for (const auto& e : ex) {
      if (std::isnan(d.t_ax) && !e.maximum) d.t_ax = e.t, d.dx_at_t_ax_a = e.y;
      if (!std::isnan(d.t_ax)) after.push_back(e);
    }
    d.extrema = int(after.size());
    for (const auto& e : after)
      if (e.maximum) {
        d.first_swing_a = e.y - d.dx_at_t_ax_a;
        break;
      }
    if (!std::isnan(d.t_ax)) {
      try {
        d.omega = oscillationFrequency(dx, d.t_ax, o.min_swing_a);
        d.has_frequency = true;
      } catch (const std::invalid_argument&) {
      }
      try {
        d.damping = fitDamping(after, o.skip_periods);
        d.has_damping = true;
      } catch (const std::invalid_argument&) {
      }
    }
  }
  for (std::size_t k = 0; k < o.focus_tol_a.size(); ++k) {
    d.t_focus_lateral[k] = focusingTime(zl, d.z_lead_eq_h, o.focus_tol_a[k] / c.h_over_a);
    d.t_focus_axial[k] = focusingTime(dx, d.dx_eq_a, o.focus_tol_a[k]);
  }
  return d;
}

}  // namespace softpair::analysis
