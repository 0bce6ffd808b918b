#include "analysis/critical.hpp"

#include "analysis/fit.hpp"
#include "analysis/oscillation.hpp"

#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace softpair::analysis {

namespace {
// λ and its standard error from the line through log|z| (fitExponential: GSL,
// the error from the scatter).
GrowthRate rateOf(const std::vector<double>& t, const std::vector<double>& abs_z) {
  const LinearFit f = fitExponential(t, abs_z);
  GrowthRate g;
  g.rate = f.slope;
  g.rate_err = std::sqrt(f.cov11);
  g.t_from = t.front();
  g.t_to = t.back();
  g.points = int(t.size());
  return g;
}
}  // namespace

GrowthRate lateralGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double z_max,
                             double z_min, double min_span) {
  if (t.size() != z.size()) throw std::invalid_argument("lateralGrowthRate: t and z differ in length");
  if (!(z_max > 0) || !(z_min >= 0) || !(z_min < z_max))
    throw std::invalid_argument("lateralGrowthRate: needs 0 <= z_min < z_max");
  std::vector<double> tt, az;
  int sign = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_from) continue;
    if (std::fabs(z[i]) > z_max) {
      if (tt.empty()) continue;  // not yet inside (a run released farther out)
      break;                     // left it (growing towards an off-centre equilibrium)
    }
    if (std::fabs(z[i]) < z_min) break;  // into the noise floor
    if (z[i] == 0 || !std::isfinite(z[i]))
      throw std::runtime_error("lateralGrowthRate: z is " + std::to_string(z[i]) + " at t = " + std::to_string(t[i]));
    const int s = z[i] > 0 ? 1 : -1;
    if (sign != 0 && s != sign)
      throw std::runtime_error("lateralGrowthRate: z crosses the centre at t = " + std::to_string(t[i]) +
                               " (an oscillation, not an exponential)");
    sign = s;
    tt.push_back(t[i]);
    az.push_back(std::fabs(z[i]));
  }
  // Past the window: back out of the noise floor on the other side is an
  // oscillation too (a pair's lateral spiral crosses the floor on its way).
  for (std::size_t i = 0; sign != 0 && i < t.size(); ++i)
    if (t[i] > (tt.empty() ? t_from : tt.back()) && std::fabs(z[i]) >= std::max(z_min, 1e-300) && (z[i] > 0 ? 1 : -1) != sign)
      throw std::runtime_error("lateralGrowthRate: z crosses the centre at t <= " + std::to_string(t[i]) +
                               " (an oscillation, not an exponential)");
  if (tt.size() < 4)
    throw std::runtime_error("lateralGrowthRate: " + std::to_string(tt.size()) + " points with t >= " + std::to_string(t_from) +
                             " and |z| <= " + std::to_string(z_max) + ", need 4");
  if (tt.back() - tt.front() < min_span)
    throw std::runtime_error("lateralGrowthRate: the window spans " + std::to_string(tt.back() - tt.front()) + " < " +
                             std::to_string(min_span) + " (from t = " + std::to_string(tt.front()) + ")");
  return rateOf(tt, az);
}

GrowthRate envelopeGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double min_swing) {
  if (t.size() != z.size()) throw std::invalid_argument("envelopeGrowthRate: t and z differ in length");
  Curve c;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (c.x.empty() || t[i] > c.x.back()) c.x.push_back(t[i]), c.y.push_back(z[i]);
  std::vector<double> tt, az;
  for (const auto& e : findExtrema(c, min_swing))
    if (e.t >= t_from && e.y != 0 && e.t > c.x.front() && e.t < c.x.back())  // the series' ends are no extrema
      tt.push_back(e.t), az.push_back(std::fabs(e.y));
  if (tt.size() < 3)
    throw std::runtime_error("envelopeGrowthRate: " + std::to_string(tt.size()) + " extrema with t >= " + std::to_string(t_from) +
                             ", need 3");
  return rateOf(tt, az);
}

namespace {
struct SpiralData {
  const std::vector<double>* tau;  // t - t0
  const std::vector<double>* z;
};
// residual_i = exp(λ τ_i) (a cos ω τ_i + b sin ω τ_i) - z_i; parameters (a, b, λ, ω)
int spiralF(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* d = static_cast<const SpiralData*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1), l = gsl_vector_get(p, 2), w = gsl_vector_get(p, 3);
  for (std::size_t i = 0; i < d->tau->size(); ++i) {
    const double x = (*d->tau)[i];
    gsl_vector_set(f, i, std::exp(l * x) * (a * std::cos(w * x) + b * std::sin(w * x)) - (*d->z)[i]);
  }
  return GSL_SUCCESS;
}
int spiralDf(const gsl_vector* p, void* data, gsl_matrix* J) {
  const auto* d = static_cast<const SpiralData*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1), l = gsl_vector_get(p, 2), w = gsl_vector_get(p, 3);
  for (std::size_t i = 0; i < d->tau->size(); ++i) {
    const double x = (*d->tau)[i], e = std::exp(l * x), c = std::cos(w * x), s = std::sin(w * x);
    gsl_matrix_set(J, i, 0, e * c);
    gsl_matrix_set(J, i, 1, e * s);
    gsl_matrix_set(J, i, 2, x * e * (a * c + b * s));
    gsl_matrix_set(J, i, 3, x * e * (b * c - a * s));
  }
  return GSL_SUCCESS;
}
}  // namespace

GrowthRate spiralGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double z_max,
                            double* omega) {
  if (t.size() != z.size()) throw std::invalid_argument("spiralGrowthRate: t and z differ in length");
  if (!(z_max > 0)) throw std::invalid_argument("spiralGrowthRate: needs z_max > 0");
  std::vector<double> tau, zz, crossings;
  double t0 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_from) continue;
    if (!std::isfinite(z[i])) throw std::runtime_error("spiralGrowthRate: z is not finite at t = " + std::to_string(t[i]));
    if (std::fabs(z[i]) > z_max) break;  // out of the linear regime
    if (tau.empty()) t0 = t[i];
    else if ((z[i] > 0) != (zz.back() > 0) && z[i] != 0) {
      // linear interpolation of the crossing between the two samples
      const double tp = t0 + tau.back();
      crossings.push_back(tp + (t[i] - tp) * zz.back() / (zz.back() - z[i]));
    }
    tau.push_back(t[i] - t0);
    zz.push_back(z[i]);
  }
  if (crossings.size() < 2)
    throw std::runtime_error("spiralGrowthRate: " + std::to_string(crossings.size()) + " zero crossings with t >= " +
                             std::to_string(t_from) + " and |z| <= " + std::to_string(z_max) + ", need 2");
  if (tau.size() < 8) throw std::runtime_error("spiralGrowthRate: fewer than 8 points in the window");
  // Start: ω from the mean spacing of the crossings (half periods), λ = 0,
  // a and b from the linear least squares at that ω.
  const double w0 = std::numbers::pi * double(crossings.size() - 1) / (crossings.back() - crossings.front());
  double scc = 0, sss = 0, scs = 0, szc = 0, szs = 0;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const double c = std::cos(w0 * tau[i]), s = std::sin(w0 * tau[i]);
    scc += c * c, sss += s * s, scs += c * s, szc += zz[i] * c, szs += zz[i] * s;
  }
  const double det = scc * sss - scs * scs;
  double x0[4] = {det != 0 ? (szc * sss - szs * scs) / det : zz.front(), det != 0 ? (szs * scc - szc * scs) / det : 0, 0.0, w0};
  SpiralData data{&tau, &zz};
  const NonlinearFit nl =
      fitNonlinear(spiralF, spiralDf, tau.size(), &data, {x0[0], x0[1], x0[2], x0[3]}, 400, 1e-12, 1e-12, 1e-14);
  const int status = nl.status;
  GrowthRate g;
  g.rate = nl.x[2];
  const double wf = nl.x[3];
  g.rate_err = nl.err[2];  // scaled by the residual (no given errors)
  if (status != GSL_SUCCESS || !std::isfinite(g.rate) || !(wf > 0))
    throw std::runtime_error("spiralGrowthRate: the fit did not converge (GSL status " + std::to_string(status) + ")");
  g.t_from = t0;
  g.t_to = t0 + tau.back();
  g.points = int(tau.size());
  if (omega) *omega = wf;
  return g;
}

RateZero rateZero(const std::vector<double>& p, const std::vector<double>& rate, const std::vector<double>& err,
                  int per_side) {
  const std::size_t n = p.size();
  if (rate.size() != n || err.size() != n) throw std::invalid_argument("rateZero: p, rate and err differ in length");
  if (per_side < 1) throw std::invalid_argument("rateZero: per_side must be >= 1");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  RateZero z;
  // Bracketed: every negative rate lies below every positive one.
  long last_neg = -1, first_pos = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (rate[order[k]] < 0) last_neg = long(k);
    if (rate[order[k]] > 0 && first_pos < 0) first_pos = long(k);
  }
  z.bracketed = last_neg >= 0 && first_pos >= 0 && last_neg < first_pos;
  std::vector<std::size_t> use;
  if (z.bracketed) {
    z.below = p[order[std::size_t(last_neg)]];
    z.above = p[order[std::size_t(first_pos)]];
    for (long k = std::max(0L, last_neg - per_side + 1); k <= last_neg; ++k) use.push_back(order[std::size_t(k)]);
    for (long k = first_pos; k < std::min(long(n), first_pos + per_side); ++k) use.push_back(order[std::size_t(k)]);
  } else {
    use = order;
  }
  std::vector<double> x, y, w;
  for (std::size_t i : use) {
    if (!(err[i] > 0)) throw std::invalid_argument("rateZero: every error must be > 0");
    x.push_back(p[i]);
    y.push_back(rate[i]);
    w.push_back(1.0 / (err[i] * err[i]));
  }
  if (x.size() < 2 || *std::max_element(x.begin(), x.end()) == *std::min_element(x.begin(), x.end()))
    throw std::invalid_argument("rateZero: needs two points with distinct parameters");
  double c0, c1, cov00, cov01, cov11, chisq;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
  if (!(c1 != 0)) throw std::runtime_error("rateZero: the rate does not change with the parameter");
  if (x.size() > 2) {
    const double s = chisq / double(x.size() - 2);
    if (s > 1) cov00 *= s, cov01 *= s, cov11 *= s;
  }
  z.value = -c0 / c1;
  // root r = -c0/c1: dr/dc0 = -1/c1, dr/dc1 = c0/c1² = -r/c1
  const double var = (cov00 + 2 * z.value * cov01 + z.value * z.value * cov11) / (c1 * c1);
  z.err = std::sqrt(std::max(0.0, var));
  z.points = int(x.size());
  return z;
}

}  // namespace softpair::analysis
