#include "analysis/migration.hpp"

#include "analysis/fit.hpp"

#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace softpair::analysis {

void EquilibriumCriterion::validate() const {
  if (!(window > 0) || !std::isfinite(window)) throw std::invalid_argument("equilibrium window must be > 0 advection times");
  if (!(max_speed > 0) || !std::isfinite(max_speed)) throw std::invalid_argument("equilibrium max_speed must be > 0");
}

const char* name(EquilibriumType t) {
  switch (t) {
    case EquilibriumType::Centre: return "centre";
    case EquilibriumType::FaceAxis: return "face axis";
    case EquilibriumType::Diagonal: return "diagonal";
    default: return "other";
  }
}

EquilibriumType classifyPosition(double y, double z, double tol, double* off_line) {
  const double r = std::hypot(y, z);
  const double face = std::min(std::fabs(y), std::fabs(z));
  const double diag = std::fabs(std::fabs(y) - std::fabs(z)) / std::sqrt(2.0);
  EquilibriumType t = EquilibriumType::Other;
  double off = std::min({r, face, diag});
  if (r < tol) t = EquilibriumType::Centre, off = r;
  else if (face < tol && face <= diag) t = EquilibriumType::FaceAxis, off = face;
  else if (diag < tol) t = EquilibriumType::Diagonal, off = diag;
  if (off_line) *off_line = off;
  return t;
}

namespace {
// The samples of a trajectory the analysis can use; throws otherwise.
std::size_t checkedLength(const CrossSectionTrajectory& tr) {
  const std::size_t n = tr.t.size();
  if (tr.y.size() != n || tr.z.size() != n) throw std::invalid_argument("trajectory: t, y and z differ in length");
  if (n < 3) throw std::invalid_argument("trajectory: fewer than 3 samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(tr.t[i] > tr.t[i - 1])) throw std::invalid_argument("trajectory: time does not increase");
  return n;
}
}  // namespace

Equilibrium findEquilibrium(const CrossSectionTrajectory& tr, const EquilibriumCriterion& c, double line_tol) {
  c.validate();
  const std::size_t n = checkedLength(tr);
  // speed[i]: between samples i and i + 1
  std::vector<double> speed(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
    speed[i] = std::hypot(tr.y[i + 1] - tr.y[i], tr.z[i + 1] - tr.z[i]) / (tr.t[i + 1] - tr.t[i]);
  Equilibrium e;
  // The earliest start whose window is settled: scan backwards from the end
  // keeping the last sample index from which every speed stays below.
  std::size_t settled_from = n - 1;  // speeds [settled_from, n - 1) are all <= max_speed
  while (settled_from > 0 && speed[settled_from - 1] <= c.max_speed) --settled_from;
  // Every start in [settled_from, ...) has a settled future; the earliest one
  // whose window fits in the series is settled_from itself.
  if (tr.t.back() - tr.t[settled_from] < c.window) return e;
  std::size_t end = settled_from;
  while (end + 1 < n && tr.t[end + 1] <= tr.t[settled_from] + c.window) ++end;
  double sy = 0, sz = 0, vmax = 0;
  for (std::size_t i = settled_from; i <= end; ++i) {
    sy += tr.y[i];
    sz += tr.z[i];
    if (i < end) vmax = std::max(vmax, speed[i]);
  }
  const double m = double(end - settled_from + 1);
  e.reached = true;
  e.t_reached = tr.t[settled_from];
  e.y = sy / m;
  e.z = sz / m;
  e.r = std::hypot(e.y, e.z);
  e.type = classifyPosition(e.y, e.z, line_tol, &e.off_line);
  e.max_speed_seen = vmax;
  return e;
}

void AngularDriftOptions::validate() const {
  if (!(tail_fraction > 0 && tail_fraction <= 1)) throw std::invalid_argument("angular drift: tail_fraction must be in (0, 1]");
  if (!(radial_band > 0) || !std::isfinite(radial_band)) throw std::invalid_argument("angular drift: radial_band must be > 0");
  if (!(min_r >= 0) || !std::isfinite(min_r)) throw std::invalid_argument("angular drift: min_r must be >= 0");
  if (!(line_tol > 0) || !std::isfinite(line_tol)) throw std::invalid_argument("angular drift: line_tol must be > 0");
}

namespace {
double angleFromFaceAxis(double y, double z) {
  const double a = std::fabs(y), b = std::fabs(z);
  return std::atan2(std::min(a, b), std::max(a, b));  // [0, pi/4]
}
}  // namespace

AngularDrift fitAngularDrift(const CrossSectionTrajectory& tr, const AngularDriftOptions& o) {
  o.validate();
  const std::size_t n = checkedLength(tr);
  AngularDrift d;
  d.r_end = std::hypot(tr.y.back(), tr.z.back());
  d.theta_end = angleFromFaceAxis(tr.y.back(), tr.z.back());
  const double quarter = std::atan(1.0);
  if (d.r_end < o.min_r) {
    d.heading = EquilibriumType::Centre;
    d.reason = "near the centre (r < min_r): the angle is not followed";
    return d;
  }
  const EquilibriumType at = classifyPosition(tr.y.back(), tr.z.back(), o.line_tol);
  if (at != EquilibriumType::Other) {
    d.heading = at;
    d.reason = "on the line at the end";
    return d;
  }
  d.t_from = tr.t.front() + (1 - o.tail_fraction) * (tr.t.back() - tr.t.front());
  std::vector<double> t, u;
  for (std::size_t i = 0; i < n; ++i) {
    if (tr.t[i] < d.t_from) continue;
    const double r = std::hypot(tr.y[i], tr.z[i]);
    if (std::fabs(r - d.r_end) > o.radial_band * d.r_end) {
      d.reason = "the tail is not on the slow manifold: r changes by more than radial_band";
      return d;
    }
    const double th = angleFromFaceAxis(tr.y[i], tr.z[i]);
    if (th <= 0 || th >= quarter) {
      d.reason = "the tail touches a line";
      return d;
    }
    t.push_back(tr.t[i]);
    u.push_back(std::log(std::tan(2 * th)));
  }
  if (t.size() < 6) {
    d.reason = "fewer than 6 samples in the tail";
    return d;
  }
  const LinearFit f = fitLinear(t, u);
  double mean = 0, ss = 0;
  for (double v : u) mean += v;
  mean /= double(u.size());
  for (double v : u) ss += (v - mean) * (v - mean);
  d.r2 = ss > 0 ? 1 - f.sumsq / ss : 0;
  d.A = f.slope / 4;
  d.A_err = std::sqrt(f.cov11) / 4;
  const std::size_t h = t.size() / 2;
  d.A_first = fitLinear({t.begin(), t.begin() + long(h)}, {u.begin(), u.begin() + long(h)}).slope / 4;
  d.A_second = fitLinear({t.begin() + long(h), t.end()}, {u.begin() + long(h), u.end()}).slope / 4;
  d.fitted = true;
  if (!(d.A != 0)) {
    d.reason = "no drift";
    return d;
  }
  // Within line_tol of the line: the diagonal at r sin(pi/4 - theta) < tol,
  // the face axis at r sin theta < tol.
  const double s = std::min(1.0, o.line_tol / d.r_end);
  const double theta_line = d.A > 0 ? quarter - std::asin(s) : std::asin(s);
  d.heading = d.A > 0 ? EquilibriumType::Diagonal : EquilibriumType::FaceAxis;
  d.t_to_line = std::max(0.0, (std::log(std::tan(2 * theta_line)) - std::log(std::tan(2 * d.theta_end))) / (4 * d.A));
  d.reason = std::string("drifting towards the ") + name(d.heading);
  return d;
}

void RadialApproachOptions::validate() const {
  if (!(t_from >= 0) || !std::isfinite(t_from)) throw std::invalid_argument("radial approach t_from must be >= 0 advection times");
  if (!(line_tol > 0) || !std::isfinite(line_tol)) throw std::invalid_argument("radial approach line_tol must be > 0");
  if (!(min_relaxations > 0) || !std::isfinite(min_relaxations))
    throw std::invalid_argument("radial approach min_relaxations must be > 0");
  if (!(max_shift > 0) || !std::isfinite(max_shift)) throw std::invalid_argument("radial approach max_shift must be > 0");
}

namespace {
struct ApproachData {
  const std::vector<double>* tau;  // t - t0
  const std::vector<double>* r;
};
// residual_i = r_eq + B exp(-k tau_i) - r_i; parameters (r_eq, B, k = 1 / T)
int approachF(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* d = static_cast<const ApproachData*>(data);
  const double req = gsl_vector_get(p, 0), B = gsl_vector_get(p, 1), k = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < d->tau->size(); ++i)
    gsl_vector_set(f, i, req + B * std::exp(-k * (*d->tau)[i]) - (*d->r)[i]);
  return GSL_SUCCESS;
}
int approachDf(const gsl_vector* p, void* data, gsl_matrix* J) {
  const auto* d = static_cast<const ApproachData*>(data);
  const double B = gsl_vector_get(p, 1), k = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < d->tau->size(); ++i) {
    const double x = (*d->tau)[i], e = std::exp(-k * x);
    gsl_matrix_set(J, i, 0, 1.0);
    gsl_matrix_set(J, i, 1, e);
    gsl_matrix_set(J, i, 2, -x * B * e);
  }
  return GSL_SUCCESS;
}
}  // namespace

namespace {
// r = r_eq + B exp(-k tau) by GSL from a start: k from the halves' steps,
// r_eq the geometric series' limit (the samples must step monotonically).
NonlinearFit fitOneExponential(const std::vector<double>& tau, const std::vector<double>& r) {
  const std::size_t h = std::size_t(std::lower_bound(tau.begin(), tau.end(), tau.back() / 2) - tau.begin());
  const double s1 = r[h] - r[0], s2 = r.back() - r[h], rho = s2 / s1;
  double k0 = 1.0 / tau.back(), req0 = r.back();
  if (rho > 0 && rho < 1) {
    k0 = -std::log(rho) / tau[h];
    req0 = r.back() + s2 * rho / (1 - rho);
  }
  ApproachData data{&tau, &r};
  return fitNonlinear(approachF, approachDf, tau.size(), &data, {req0, r[0] - req0, k0}, 400, 1e-12, 1e-12, 1e-14);
}
}  // namespace

RadialApproach fitRadialApproach(const CrossSectionTrajectory& tr, const RadialApproachOptions& o) {
  o.validate();
  const std::size_t n = checkedLength(tr);
  RadialApproach a;
  a.line = classifyPosition(tr.y.front(), tr.z.front(), o.line_tol);
  if (a.line != EquilibriumType::Diagonal && a.line != EquilibriumType::FaceAxis) {
    a.reason = "the start is on no diagonal or face axis";
    return a;
  }
  std::vector<double> tau, r;
  for (std::size_t i = 0; i < n; ++i) {
    if (tr.t[i] < o.t_from) continue;
    if (classifyPosition(tr.y[i], tr.z[i], o.line_tol) != a.line) {
      a.reason = std::string("the capsule leaves the ") + name(a.line) + " at t = " + std::to_string(tr.t[i]);
      return a;
    }
    if (tau.empty()) a.t_from = tr.t[i];
    tau.push_back(tr.t[i] - a.t_from);
    r.push_back(std::hypot(tr.y[i], tr.z[i]));
  }
  a.points = int(r.size());
  if (r.size() < 9) {
    a.reason = "fewer than 9 samples after t_from";
    return a;
  }
  a.t_to = a.t_from + tau.back();
  // The sample nearest a time in the span.
  const auto at = [&](double x) {
    const std::size_t j = std::size_t(std::lower_bound(tau.begin(), tau.end(), x) - tau.begin());
    return std::min(j, tau.size() - 1);
  };
  // One exponential steps the same way by less and less: check it on thirds.
  const std::size_t q1 = at(tau.back() / 3), q2 = at(2 * tau.back() / 3);
  const double d1 = r[q1] - r[0], d2 = r[q2] - r[q1], d3 = r.back() - r[q2];
  if (!(d1 * d2 > 0 && d2 * d3 > 0 && std::fabs(d2) < std::fabs(d1) && std::fabs(d3) < std::fabs(d2))) {
    a.reason = "r does not approach monotonically (the thirds of the span do not step the same way by less)";
    return a;
  }
  const NonlinearFit nl = fitOneExponential(tau, r);
  const double k = nl.x[2];
  if (nl.status != GSL_SUCCESS || !(k > 0) || !std::isfinite(nl.x[0])) {
    a.reason = "the fit did not converge to a decaying approach (GSL status " + std::to_string(nl.status) + ")";
    return a;
  }
  a.fitted = true;
  a.r_eq = nl.x[0];
  a.r_eq_err = nl.err[0];
  a.B = nl.x[1];
  a.T = 1 / k;
  a.T_err = nl.err[2] / (k * k);
  a.rms = std::sqrt(nl.chisq / double(tau.size()));
  a.relaxations = tau.back() / a.T;
  // The model check: the same fit over the last two thirds of the span.
  std::vector<double> tau2, r2;
  for (std::size_t i = q1; i < tau.size(); ++i) tau2.push_back(tau[i] - tau[q1]), r2.push_back(r[i]);
  const NonlinearFit late = fitOneExponential(tau2, r2);
  if (late.status == GSL_SUCCESS && late.x[2] > 0 && std::isfinite(late.x[0])) a.r_eq_shift = late.x[0] - a.r_eq;
  const bool long_enough = a.relaxations >= o.min_relaxations;
  const bool holds = std::fabs(a.r_eq_shift) <= o.max_shift;  // false for NaN
  a.decided = long_enough && holds;
  a.reason = std::string("approaching r_eq on the ") + name(a.line) + (a.B > 0 ? " from outside" : " from inside") +
             (long_enough ? "" : ", over less than min_relaxations relaxation times") +
             (holds ? "" : ", one exponential does not hold (the late refit moves r_eq by more than max_shift)");
  return a;
}

}  // namespace softpair::analysis
