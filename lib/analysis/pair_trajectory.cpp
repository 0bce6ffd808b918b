#include "analysis/pair_trajectory.hpp"

#include "analysis/oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace softpair::analysis {

namespace {
void need(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("pair criteria: ") + field + " " + what);
}
std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[240];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}
}  // namespace

void PairCriteria::validate() const {
  need(box_length_a > 0 && std::isfinite(box_length_a), "box_length_a", "must be > 0");
  need(scatter_distance_a > 0 && scatter_distance_a < 0.5 * box_length_a, "scatter_distance_a",
       "must lie in (0, L/2): beyond L/2 the nearest image is the other side's");
  need(pass_margin_a >= 0 && std::isfinite(pass_margin_a), "pass_margin_a", "must be >= 0");
  need(swap_margin_h > 0 && swap_margin_h < 1, "swap_margin_h", "must lie in (0, 1)");
  need(settle_window > 0 && std::isfinite(settle_window), "settle_window", "must be > 0 advection times");
  need(settle_speed_a > 0 && std::isfinite(settle_speed_a), "settle_speed_a", "must be > 0");
  need(h_over_a > 0 && std::isfinite(h_over_a), "h_over_a", "must be > 0");
  need(interaction_range_h > 0 && interaction_range_h * h_over_a < scatter_distance_a, "interaction_range_h",
       "must be > 0 and below the scatter distance");
  need(converge_window_hu > 0 && std::isfinite(converge_window_hu), "converge_window_hu", "must be > 0 (units of h / U_max)");
  need(converge_window_max_factor >= 1 && std::isfinite(converge_window_max_factor), "converge_window_max_factor", "must be >= 1");
  need(converge_min_swing_a > 0 && std::isfinite(converge_min_swing_a), "converge_min_swing_a", "must be > 0");
  need(converge_band_a >= 0 && std::isfinite(converge_band_a), "converge_band_a", "must be >= 0");
  need(partial_lateral_band_h > 0 && std::isfinite(partial_lateral_band_h), "partial_lateral_band_h",
       "must be > 0 (units of h)");
}

const char* name(PairType t) {
  switch (t) {
    case PairType::SwapScatter: return "swap & scatter";
    case PairType::PassScatter: return "pass & scatter";
    case PairType::Capture: return "capture";
    case PairType::Scatter: return "scatter";
    case PairType::SwapCapture: return "swap & capture";
    case PairType::PassCapture: return "pass & capture";
    default: return "undecided";
  }
}

const char* name(PairStability s) {
  switch (s) {
    case PairStability::Stable: return "stable";
    case PairStability::PartiallyStable: return "partially stable";
    default: return "-";
  }
}

bool isCapture(PairType t) {
  return t == PairType::Capture || t == PairType::SwapCapture || t == PairType::PassCapture;
}

double nearestImage(double dx, double box_length) { return dx - box_length * std::round(dx / box_length); }

namespace {
// Whether the axial order flipped anywhere in the series (a pass approaches).
bool passed_any(const PairSeries& s, double offset, const PairCriteria& c) {
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.x_lead_a[i] - s.x_lag_a[i] - offset < -c.pass_margin_a) return true;
  return false;
}

// max - min of value(i) over the outputs from t_from on (the last window).
template <class F>
double rangeFrom(const PairSeries& s, double t_from, F value) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= t_from) lo = std::min(lo, value(i)), hi = std::max(hi, value(i));
  return hi - lo;
}

// The paper's stable pairs converge (Table 3): a pair still ringing at its
// maximum length, |dx| oscillating about a constant with a decaying
// amplitude, is stable though the speed rule has not yet called it settled
// (PairCriteria::convergeWindow). Fills r and returns true when it is.
bool convergingAtEnd(const PairSeries& s, const std::vector<double>& dx, const PairCriteria& c, PairClass& r) {
  const double t_from = s.t.back() - c.convergeWindow();
  const auto absDxSince = [&](double t0) {  // |dx| from t0 on
    Curve c;
    for (std::size_t i = 0; i < s.t.size(); ++i)
      if (s.t[i] >= t0) c.x.push_back(s.t[i]), c.y.push_back(std::fabs(dx[i]));
    return c;
  };
  const Curve tail = absDxSince(t_from);
  if (tail.x.size() < 3) return false;
  // Stable at dx_eq (|dx| signed as at the end), z the last settle window's means.
  const auto accept = [&](double dx_eq_abs) {
    double sl = 0, sg = 0, m = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i)
      if (s.t[i] >= s.t.back() - c.settle_window) sl += s.z_lead_h[i], sg += s.z_lag_h[i], m += 1;
    r.stability = PairStability::Stable;
    r.converging = true;
    r.dx_eq_a = std::copysign(dx_eq_abs, dx.back());
    r.z_lead_eq_h = sl / m;
    r.z_lag_eq_h = sg / m;
  };
  const double band_dx = rangeFrom(s, t_from, [&](std::size_t i) { return std::fabs(dx[i]); });
  const double band_z = std::max(rangeFrom(s, t_from, [&](std::size_t i) { return c.h_over_a * s.z_lead_h[i]; }),
                                 rangeFrom(s, t_from, [&](std::size_t i) { return c.h_over_a * s.z_lag_h[i]; }));
  char buf[240];
  if (std::max(band_dx, band_z) <= c.converge_band_a) {
    accept(r.tail_dx_mean_a);  // the last settle window's mean |dx|
    r.converge_span = c.convergeWindow();
    std::snprintf(buf, sizeof buf,
                  "converged at the end: |dx| and z within %.3g a and %.3g a over the last %.4g t_ad (band %.3g a), "
                  "|dx| = %.4g a",
                  band_dx, band_z, c.convergeWindow(), c.converge_band_a, r.tail_dx_mean_a);
    r.reason = buf;
    return true;
  }
  auto extrema = findExtrema(tail, c.converge_min_swing_a);
  // A ring slower than the window (fewer than four extrema: 1.5 periods) is
  // judged over its last four, found within converge_window_max_factor
  // windows: a damped ring is stable whatever its period, but only on four
  // extrema, the fewest that leave the fit a degree of freedom.
  double window = c.convergeWindow();
  if (extrema.size() < 4) {
    const Curve longer = absDxSince(s.t.back() - c.converge_window_max_factor * window);
    if (longer.x.size() < 3) return false;
    extrema = findExtrema(longer, c.converge_min_swing_a);
    if (extrema.size() < 4) return false;
    extrema.erase(extrema.begin(), extrema.end() - 4);
    window = s.t.back() - extrema.front().t;
  }
  DampingFit fit;
  try {
    fit = fitDamping(extrema, 0);
  } catch (const std::invalid_argument&) {
    return false;
  }
  // Significantly damped, and by at least half over the window (an undamped
  // ring fits gamma ~ 0 with a tiny error on clean data).
  if (!fit.converged || !(fit.gamma > 3 * fit.gamma_err) || !(fit.gamma * window >= std::log(2.0)) ||
      !std::isfinite(fit.y_eq))
    return false;
  accept(fit.y_eq);
  r.converge_gamma = fit.gamma;
  r.converge_gamma_err = fit.gamma_err;
  r.converge_span = window;
  std::snprintf(buf, sizeof buf,
                "converging at the end: |dx| rings about %.4g a, its amplitude decaying at %.3g +- %.2g per t_ad "
                "(%d extrema over the last %.4g t_ad)",
                fit.y_eq, fit.gamma, fit.gamma_err, fit.points, window);
  r.reason = buf;
  return true;
}
}  // namespace

PairClass classifyPair(const PairSeries& s, const PairCriteria& c, bool at_end) {
  c.validate();
  const std::size_t n = s.t.size();
  if (s.x_lead_a.size() != n || s.x_lag_a.size() != n || s.z_lead_h.size() != n || s.z_lag_h.size() != n)
    throw std::invalid_argument("pair series: t, x and z differ in length");
  if (n < 2) throw std::invalid_argument("pair series: fewer than 2 samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(s.t[i] > s.t[i - 1])) throw std::invalid_argument("pair series: time does not increase");
  PairClass r;
  // The start's nearest image defines the pair; the unwrapped distance is
  // counted from it, so the axial order flips exactly when the lagging
  // capsule overtakes, however many periods the coordinates are apart.
  const double offset = (s.x_lead_a[0] - s.x_lag_a[0]) - nearestImage(s.x_lead_a[0] - s.x_lag_a[0], c.box_length_a);
  r.dx0_a = s.x_lead_a[0] - s.x_lag_a[0] - offset;
  if (!(r.dx0_a > 0)) throw std::invalid_argument("pair series: the leading capsule does not start ahead (dx0 <= 0)");
  if (!(r.dx0_a < c.scatter_distance_a))
    throw std::invalid_argument("pair series: the start dx0 is already at the scatter distance");

  std::vector<double> dx(n);  // nearest image, signed: negative after a pass
  for (std::size_t i = 0; i < n; ++i) dx[i] = nearestImage(s.x_lead_a[i] - s.x_lag_a[i], c.box_length_a);
  r.dx_end_a = dx.back();

  // Events in time order, up to the scatter (after it the pair no longer interacts).
  bool armed = false;  // the lagging capsule was nearer the centre by the margin
  std::size_t last = n - 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::fabs(dx[i]) >= c.scatter_distance_a) {
      r.t_scatter = s.t[i];
      last = i;
      break;
    }
    if (r.t_pass < 0 && s.x_lead_a[i] - s.x_lag_a[i] - offset < -c.pass_margin_a) r.t_pass = s.t[i];
    if (r.t_pass < 0 && r.t_swap < 0) {
      const double d = std::fabs(s.z_lag_h[i]) - std::fabs(s.z_lead_h[i]);
      if (d <= -c.swap_margin_h) armed = true;
      if (armed && d >= c.swap_margin_h) r.t_swap = s.t[i];
    }
  }
  const bool passed = r.t_pass >= 0, swapped = r.t_swap >= 0;

  r.dx_min_a = INFINITY;
  r.dx_max_a = 0;
  for (std::size_t i = 0; i <= last; ++i) {
    r.dx_min_a = std::min(r.dx_min_a, std::fabs(dx[i]));
    r.dx_max_a = std::max(r.dx_max_a, std::fabs(dx[i]));
  }
  r.approached = r.dx_min_a < r.dx0_a - 0.1 || passed_any(s, offset, c);

  // The tail: |dx| over the last window of what was classified.
  {
    const double t_from = s.t[last] - c.settle_window;
    double sw = 0, st = 0, sd = 0, stt = 0, std_ = 0;
    r.tail_dx_min_a = INFINITY;
    r.tail_dx_max_a = -INFINITY;
    for (std::size_t i = 0; i <= last; ++i) {
      if (s.t[i] < t_from) continue;
      const double d = std::fabs(dx[i]);
      sw += 1, st += s.t[i], sd += d, stt += s.t[i] * s.t[i], std_ += s.t[i] * d;
      r.tail_dx_min_a = std::min(r.tail_dx_min_a, d);
      r.tail_dx_max_a = std::max(r.tail_dx_max_a, d);
    }
    r.tail_dx_mean_a = sd / sw;
    const double den = sw * stt - st * st;
    r.tail_dx_slope = den > 0 ? (sw * std_ - st * sd) / den : 0;
  }

  if (r.t_scatter >= 0) {
    r.type = passed ? PairType::PassScatter : swapped ? PairType::SwapScatter : PairType::Scatter;
    r.decided = true;
    r.t_decided = r.t_scatter;
    r.reason = fmt("axial distance reached %.3g a at t = %.6g", c.scatter_distance_a, r.t_scatter);
    return r;
  }
  const PairType capture = passed ? PairType::PassCapture : swapped ? PairType::SwapCapture : PairType::Capture;
  const PairType scatter = passed ? PairType::PassScatter : swapped ? PairType::SwapScatter : PairType::Scatter;
  const double range_a = c.interaction_range_h * c.h_over_a;

  // Settled: the earliest output from which every step's change of dx,
  // z_lead and z_lag stays within settle_speed, for a whole window.
  std::size_t from = n - 1;
  auto speed = [&](std::size_t i) {  // between outputs i and i + 1, a per t_ad
    const double dt = s.t[i + 1] - s.t[i];
    return std::max({std::fabs(dx[i + 1] - dx[i]), c.h_over_a * std::fabs(s.z_lead_h[i + 1] - s.z_lead_h[i]),
                     c.h_over_a * std::fabs(s.z_lag_h[i + 1] - s.z_lag_h[i])}) /
           dt;
  };
  while (from > 0 && speed(from - 1) <= c.settle_speed_a) --from;
  if (s.t.back() - s.t[from] >= c.settle_window) {
    std::size_t end = from, done = from;
    while (end + 1 < n && s.t[end + 1] <= s.t[from] + c.settle_window) ++end;
    while (done < n && s.t[done] < s.t[from] + c.settle_window) ++done;
    double sdx = 0, sl = 0, sg = 0;
    for (std::size_t i = from; i <= end; ++i) sdx += dx[i], sl += s.z_lead_h[i], sg += s.z_lag_h[i];
    const double m = double(end - from + 1);
    r.decided = true;
    r.t_settled = s.t[from];
    r.t_decided = s.t[std::min(done, n - 1)];
    r.dx_eq_a = sdx / m;
    r.z_lead_eq_h = sl / m;
    r.z_lag_eq_h = sg / m;
    if (std::fabs(r.dx_eq_a) >= range_a) {
      r.type = scatter;
      r.frozen_apart = true;
      r.reason = fmt("settled apart from t = %.6g at dx = %.4g a, beyond the interaction range", r.t_settled, r.dx_eq_a);
      return r;
    }
    r.type = capture;
    r.stability = PairStability::Stable;
    r.reason = fmt("settled from t = %.6g at dx = %.4g a", r.t_settled, r.dx_eq_a);
    return r;
  }
  if (!at_end) {
    r.reason = "not yet decided";
    return r;
  }
  if (s.t.back() - s.t.front() < c.settle_window) {
    r.reason = "the series is shorter than one settle window";
    return r;
  }
  // At the maximum length and within reach: bounded, unless still moving
  // apart to a new largest distance.
  double before_max = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (s.t[i] < s.t.back() - c.settle_window) before_max = std::max(before_max, std::fabs(dx[i]));
  const bool separating = r.tail_dx_slope > c.settle_speed_a && r.tail_dx_max_a > before_max;
  // Beyond the interaction range a separating pair can only come back
  // through the interaction it has left: scattered, as one frozen apart there.
  const bool beyond = r.tail_dx_min_a >= range_a;
  if (separating && !beyond) {
    r.reason = fmt("still separating at the end (%.3g a per t_ad, at %.4g a)", r.tail_dx_slope, r.tail_dx_max_a);
    return r;
  }
  // Beyond the range but closing in: not frozen apart; it may yet be captured.
  if (beyond && r.tail_dx_slope < -c.settle_speed_a) {
    r.closing_in = true;
    r.reason = fmt("closing in beyond the interaction range at the end (%.3g a per t_ad, at %.4g a)",
                   r.tail_dx_slope, r.tail_dx_min_a);
    return r;
  }
  r.decided = true;
  r.t_decided = s.t.back();
  if (beyond) {
    r.type = scatter;
    r.frozen_apart = true;
    r.reason = separating ? fmt("separating beyond the interaction range at the end (%.3g a per t_ad, at %.4g a)",
                                r.tail_dx_slope, r.tail_dx_max_a)
                          : fmt("bounded beyond the interaction range at the end: |dx| in [%.4g, %.4g] a over the "
                                "last window",
                                r.tail_dx_min_a, r.tail_dx_max_a);
    return r;
  }
  if (convergingAtEnd(s, dx, c, r)) {
    r.type = capture;
    return r;
  }
  // Partially stable means laterally stable (PairCriteria::partial_lateral_band_h).
  const double t_window = s.t.back() - c.convergeWindow();
  r.tail_z_range_h = std::max(rangeFrom(s, t_window, [&](std::size_t i) { return s.z_lead_h[i]; }),
                              rangeFrom(s, t_window, [&](std::size_t i) { return s.z_lag_h[i]; }));
  if (r.tail_z_range_h > c.partial_lateral_band_h) {
    r.decided = false;
    r.t_decided = 0;
    r.reason = fmt("bounded but still migrating laterally at the end: z moved by %.3g h over the last %.4g t_ad "
                   "(|dx| in [%.4g, %.4g] a)",
                   r.tail_z_range_h, c.convergeWindow(), r.tail_dx_min_a, r.tail_dx_max_a);
    return r;
  }
  r.type = capture;
  r.stability = PairStability::PartiallyStable;
  r.reason = fmt("bounded, not settled at the end: |dx| in [%.4g, %.4g] a over the last window", r.tail_dx_min_a,
                 r.tail_dx_max_a);
  return r;
}

}  // namespace softpair::analysis
