#pragma once
// Damped oscillations of a pair on its way to equilibrium (paper §4.3-4.5,
// Figs. 12 and 14-19): extrema, the first axial minimum t_ax, focusing
// times, the oscillation frequency (from the periods between extrema and,
// as a check, from an FFT) and the damping rate fitted to the extrema, and
// the exponential law of t_ax against dx0. Pure functions on time series
// (analysis::Curve: x the time in t_ad, y the quantity); fits use GSL and
// report standard errors.
#include <vector>

#include "analysis/curve.hpp"

namespace softpair::analysis {

struct Extremum {
  double t = 0, y = 0;  // refined by the parabola through the sample and its neighbours
  bool maximum = false;
};

// Local extrema, alternating maximum and minimum, each differing from the
// previous kept one by at least min_swing (smaller wiggles, round-off and
// output noise, are merged into the larger neighbour). Throws
// std::invalid_argument on fewer than 3 samples or time not increasing.
std::vector<Extremum> findExtrema(const Curve& c, double min_swing);

// The axial attraction time t_ax (paper §4.4): the time of the first local
// minimum of dx(t) (by findExtrema); NaN when dx never turns (a monotonic series).
double firstMinimumTime(const Curve& c, double min_swing, double* value = nullptr);

// Focusing time (paper Fig. 12c): the last time |y - y_eq| exceeds tol, i.e.
// from when on the quantity stays within its equilibrium +- tol; the first
// sample's time if it never leaves. NaN when the last sample is outside
// (not focused within the series).
double focusingTime(const Curve& c, double y_eq, double tol);

struct Frequency {
  double omega = 0, omega_err = 0;  // 2 pi / mean period (rad per t_ad) and its standard error
  int periods = 0;                  // periods measured (maximum to maximum and minimum to minimum)
  double omega_fft = 0;             // the FFT's peak (rad per t_ad), interpolated between bins
};

// Omega from the periods between successive maxima and between successive
// minima at t >= t_from; the check from a GSL FFT of y - mean over [t_from,
// t_end], resampled uniformly at the series' mean spacing. Throws
// std::invalid_argument when fewer than two extrema of one kind lie there.
Frequency oscillationFrequency(const Curve& c, double t_from, double min_swing);

struct DampingFit {
  double amplitude = 0, gamma = 0, y_eq = 0, t0 = 0;  // y = y_eq +- A exp(-gamma (t - t0))
  double amplitude_err = 0, gamma_err = 0, y_eq_err = 0;  // standard errors (scaled by the fit's residual)
  int points = 0;
  double rms_residual = 0;
  bool converged = false;
};

// The paper's damping fit: A exp(-gamma (t - t0)) + y_eq through the maxima
// (+) and minima (-) after the first `skip_periods` periods (the paper
// ignores two), t0 the first extremum used; GSL nonlinear least squares
// (trust region, Levenberg-Marquardt). Throws std::invalid_argument with
// fewer than 4 extrema left.
DampingFit fitDamping(const std::vector<Extremum>& extrema, double skip_periods = 2);

struct ExponentialLaw {
  double prefactor = 0, rate = 0;  // t = prefactor exp(rate x)
  double rate_err = 0, log_prefactor_err = 0;
  int points = 0;
};

// t_ax = B exp(k dx0 / a) (paper Fig. 15: k = 0.85): a line fitted to log t
// against x (GSL), with the standard errors from its scatter. Throws on
// fewer than 3 points or t <= 0.
ExponentialLaw fitExponentialLaw(const std::vector<double>& x, const std::vector<double>& t);

}  // namespace softpair::analysis
