#include "analysis/oscillation.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/fit.hpp"

namespace softpair::analysis {

namespace {

constexpr double kTwoPi = 6.283185307179586;

void checkSeries(const Curve& c, std::size_t min_n, const char* who) {
  if (c.x.size() != c.y.size()) throw std::invalid_argument(std::string(who) + ": t and y differ in length");
  if (c.x.size() < min_n)
    throw std::invalid_argument(std::string(who) + ": fewer than " + std::to_string(min_n) + " samples");
  for (std::size_t i = 1; i < c.x.size(); ++i)
    if (!(c.x[i] > c.x[i - 1])) throw std::invalid_argument(std::string(who) + ": time does not increase");
}

// The vertex of the parabola through (t[i-1..i+1], y[i-1..i+1]).
Extremum refine(const Curve& c, std::size_t i, bool maximum) {
  const double t0 = c.x[i - 1], t1 = c.x[i], t2 = c.x[i + 1];
  const double y0 = c.y[i - 1], y1 = c.y[i], y2 = c.y[i + 1];
  const double d0 = (y1 - y0) / (t1 - t0), d1 = (y2 - y1) / (t2 - t1);
  const double curv = (d1 - d0) / (0.5 * (t2 - t0));  // second derivative
  Extremum e{t1, y1, maximum};
  if (curv != 0) {
    // slope at the midpoints; the vertex where the linear slope crosses zero
    const double tm0 = 0.5 * (t0 + t1);
    const double tv = tm0 - d0 / curv;
    if (tv > t0 && tv < t2) {
      e.t = tv;
      // y on the parabola: y1 + slope at t1 (t - t1) + curv/2 (t - t1)^2
      const double s1 = d0 + curv * (t1 - tm0);
      e.y = y1 + s1 * (tv - t1) + 0.5 * curv * (tv - t1) * (tv - t1);
    }
  }
  return e;
}

}  // namespace

std::vector<Extremum> findExtrema(const Curve& c, double min_swing) {
  checkSeries(c, 3, "findExtrema");
  if (!(min_swing > 0)) throw std::invalid_argument("findExtrema: min_swing must be > 0");
  // Hysteresis: follow the running extreme in the current direction; once
  // the series has come back from it by min_swing, it was an extremum. The
  // first one must also stand out from the start by min_swing (a small
  // first wiggle only sets the direction). The last running extreme is not
  // confirmed and not reported.
  const auto& y = c.y;
  const std::size_t n = y.size();
  std::vector<Extremum> out;
  auto keep = [&](std::size_t i, bool maximum) {
    if (i > 0 && i + 1 < n) out.push_back(refine(c, i, maximum));
  };
  int dir = 0;  // +1 rising (looking for a maximum), -1 falling, 0 not yet known
  std::size_t hi = 0, lo = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (dir >= 0 && y[i] > y[hi]) hi = i;
    if (dir <= 0 && y[i] < y[lo]) lo = i;
    if (dir == 0) {
      if (y[hi] - y[i] >= min_swing && hi > 0) {
        if (y[hi] - y[0] >= min_swing) keep(hi, true);
        dir = -1, lo = i;
      } else if (y[i] - y[lo] >= min_swing && lo > 0) {
        if (y[0] - y[lo] >= min_swing) keep(lo, false);
        dir = +1, hi = i;
      }
    } else if (dir > 0 && y[hi] - y[i] >= min_swing) {
      keep(hi, true);
      dir = -1, lo = i;
    } else if (dir < 0 && y[i] - y[lo] >= min_swing) {
      keep(lo, false);
      dir = +1, hi = i;
    }
  }
  return out;
}

double firstMinimumTime(const Curve& c, double min_swing, double* value) {
  for (const auto& e : findExtrema(c, min_swing))
    if (!e.maximum) {
      if (value) *value = e.y;
      return e.t;
    }
  if (value) *value = NAN;
  return NAN;
}

double focusingTime(const Curve& c, double y_eq, double tol) {
  checkSeries(c, 1, "focusingTime");
  if (!(tol > 0)) throw std::invalid_argument("focusingTime: tol must be > 0");
  if (std::fabs(c.y.back() - y_eq) > tol) return NAN;
  for (std::size_t i = c.x.size(); i-- > 0;)
    if (std::fabs(c.y[i] - y_eq) > tol) return c.x[i];
  return c.x.front();
}

Frequency oscillationFrequency(const Curve& c, double t_from, double min_swing) {
  checkSeries(c, 3, "oscillationFrequency");
  std::vector<double> tmax, tmin;
  for (const auto& e : findExtrema(c, min_swing))
    if (e.t >= t_from) (e.maximum ? tmax : tmin).push_back(e.t);
  std::vector<double> periods;
  for (const auto* v : {&tmax, &tmin})
    for (std::size_t i = 1; i < v->size(); ++i) periods.push_back((*v)[i] - (*v)[i - 1]);
  if (periods.empty()) throw std::invalid_argument("oscillationFrequency: fewer than two maxima or minima after t_from");
  double mean = 0;
  for (double p : periods) mean += p;
  mean /= double(periods.size());
  double var = 0;
  for (double p : periods) var += (p - mean) * (p - mean);
  const double se_period = periods.size() > 1 ? std::sqrt(var / double(periods.size() - 1) / double(periods.size())) : 0;
  Frequency f;
  f.omega = kTwoPi / mean;
  f.omega_err = kTwoPi / (mean * mean) * se_period;
  f.periods = int(periods.size());

  // FFT check: resample [t_from, t_end] at the mean spacing, remove the mean.
  std::size_t i0 = 0;
  while (i0 < c.x.size() && c.x[i0] < t_from) ++i0;
  const std::size_t m = c.x.size() - i0;
  if (m >= 8) {
    const double t_a = c.x[i0], t_b = c.x.back(), dt = (t_b - t_a) / double(m - 1);
    std::vector<double> y(m);
    Curve sub{{c.x.begin() + long(i0), c.x.end()}, {c.y.begin() + long(i0), c.y.end()}};
    double ym = 0;
    for (std::size_t k = 0; k < m; ++k) ym += (y[k] = interpolate(sub, std::min(t_b, t_a + dt * double(k))));
    ym /= double(m);
    for (double& v : y) v -= ym;
    gsl_fft_real_wavetable* wt = gsl_fft_real_wavetable_alloc(m);
    gsl_fft_real_workspace* ws = gsl_fft_real_workspace_alloc(m);
    gsl_fft_real_transform(y.data(), 1, m, wt, ws);
    gsl_fft_real_wavetable_free(wt);
    gsl_fft_real_workspace_free(ws);
    // halfcomplex: y[2k-1] = Re_k, y[2k] = Im_k for 0 < k < m/2
    std::vector<double> power(m / 2 + 1, 0);
    for (std::size_t k = 1; 2 * k < m; ++k) power[k] = y[2 * k - 1] * y[2 * k - 1] + y[2 * k] * y[2 * k];
    std::size_t kmax = 1;
    for (std::size_t k = 1; 2 * k < m; ++k)
      if (power[k] > power[kmax]) kmax = k;
    double kf = double(kmax);
    if (kmax > 1 && 2 * (kmax + 1) < m) {  // parabolic interpolation of log power between bins
      const double a = std::log(power[kmax - 1] + 1e-300), b = std::log(power[kmax]), g = std::log(power[kmax + 1] + 1e-300);
      const double den = a - 2 * b + g;
      if (den < 0) kf += 0.5 * (a - g) / den;
    }
    f.omega_fft = kTwoPi * kf / (double(m) * dt);
  }
  return f;
}

namespace {
struct DampingData {
  const std::vector<Extremum>* ex;
  double t0;
};
// residual_i = y_eq + s_i A exp(-gamma (t_i - t0)) - y_i, s_i = +1 maximum, -1 minimum
int dampingF(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* d = static_cast<const DampingData*>(data);
  const double A = gsl_vector_get(p, 0), g = gsl_vector_get(p, 1), ye = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < d->ex->size(); ++i) {
    const auto& e = (*d->ex)[i];
    gsl_vector_set(f, i, ye + (e.maximum ? 1 : -1) * A * std::exp(-g * (e.t - d->t0)) - e.y);
  }
  return GSL_SUCCESS;
}
int dampingDf(const gsl_vector* p, void* data, gsl_matrix* J) {
  const auto* d = static_cast<const DampingData*>(data);
  const double A = gsl_vector_get(p, 0), g = gsl_vector_get(p, 1);
  for (std::size_t i = 0; i < d->ex->size(); ++i) {
    const auto& e = (*d->ex)[i];
    const double s = e.maximum ? 1 : -1, ex = std::exp(-g * (e.t - d->t0));
    gsl_matrix_set(J, i, 0, s * ex);
    gsl_matrix_set(J, i, 1, -s * A * (e.t - d->t0) * ex);
    gsl_matrix_set(J, i, 2, 1.0);
  }
  return GSL_SUCCESS;
}
}  // namespace

DampingFit fitDamping(const std::vector<Extremum>& extrema, double skip_periods) {
  if (!(skip_periods >= 0)) throw std::invalid_argument("fitDamping: skip_periods must be >= 0");
  // A period: twice the mean spacing of the extrema (they alternate).
  if (extrema.size() < 2) throw std::invalid_argument("fitDamping: fewer than 2 extrema");
  const double half = (extrema.back().t - extrema.front().t) / double(extrema.size() - 1);
  const double t_skip = extrema.front().t + skip_periods * 2 * half - 0.25 * half;
  std::vector<Extremum> used;
  for (const auto& e : extrema)
    if (e.t >= t_skip) used.push_back(e);
  if (used.size() < 4) throw std::invalid_argument("fitDamping: fewer than 4 extrema after the skipped periods");
  DampingFit fit;
  fit.t0 = used.front().t;
  fit.points = int(used.size());
  // Start: y_eq the mean of the last two extrema, A the first half-swing,
  // gamma from the ratio of the first and last half-swings.
  const double ye0 = 0.5 * (used[used.size() - 1].y + used[used.size() - 2].y);
  const double A0 = std::max(1e-12, 0.5 * std::fabs(used[0].y - used[1].y));
  const double An = std::max(1e-12, 0.5 * std::fabs(used[used.size() - 1].y - used[used.size() - 2].y));
  const double g0 = std::max(1e-6, std::log(A0 / An) / std::max(1e-9, used.back().t - used.front().t));
  DampingData data{&used, fit.t0};
  const NonlinearFit nl = fitNonlinear(dampingF, dampingDf, used.size(), &data, {A0, g0, ye0}, 200, 1e-10, 1e-10, 1e-12);
  fit.converged = nl.converged;
  fit.amplitude = nl.x[0];
  fit.gamma = nl.x[1];
  fit.y_eq = nl.x[2];
  fit.amplitude_err = nl.err[0];
  fit.gamma_err = nl.err[1];
  fit.y_eq_err = nl.err[2];
  fit.rms_residual = std::sqrt(nl.chisq / double(used.size()));
  return fit;
}

ExponentialLaw fitExponentialLaw(const std::vector<double>& x, const std::vector<double>& t) {
  if (x.size() != t.size() || x.size() < 3) throw std::invalid_argument("fitExponentialLaw needs >= 3 (x, t) pairs");
  const LinearFit f = fitExponential(x, t);  // log t = log B + k x
  ExponentialLaw law;
  law.prefactor = std::exp(f.intercept);
  law.rate = f.slope;
  law.rate_err = std::sqrt(f.cov11);
  law.log_prefactor_err = std::sqrt(f.cov00);
  law.points = int(x.size());
  return law;
}

}  // namespace softpair::analysis
