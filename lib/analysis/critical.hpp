#pragma once
// Where the centreline loses its stability (paper §4.3: a single capsule
// settles on the centreline below La_cr ≈ 18 and off it above). Released a
// little off the centre, a capsule's |z| grows or decays as exp(λ t) while
// |z| is small (the lateral dynamics linearised about z = 0: the lift is odd
// in z), and λ changes sign at La_cr. This is sharper than sorting runs into
// "centred" and "off-centre" by where they end: near La_cr the approach to
// either end state slows down (λ → 0) and a settle criterion cannot tell a
// slow approach from rest. Pure functions on time series.
#include <vector>

namespace softpair::analysis {

struct GrowthRate {
  double rate = 0, rate_err = 0;  // λ (per unit of t) and its standard error (GSL, from the scatter)
  double t_from = 0, t_to = 0;    // the points fitted
  int points = 0;
};

// λ from a straight-line fit of log|z| against t over the first stretch of
// points with t >= t_from and |z| <= z_max (the linear regime: a run released
// farther out enters it as it decays, a growing one leaves it as it nears an
// off-centre equilibrium), ending where |z| falls below z_min (the noise
// floor a run decays into). Throws, naming the cause, with fewer than 4
// points in the window or a window shorter than min_span, or when z is 0 or
// changes sign inside it or at any later point with |z| >= z_min (an
// oscillation through the centre is no exponential).
GrowthRate lateralGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double z_max,
                             double z_min = 0, double min_span = 0);

// For a mode that oscillates through the centre (a pair's lateral spiral):
// the growth rate of its envelope, a straight-line fit of log|z| at the
// extrema (findExtrema, analysis/oscillation.hpp, swings of at least
// min_swing) with t >= t_from. Throws with fewer than 3 such extrema.
GrowthRate envelopeGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double min_swing);

// The same mode fitted whole: z = exp(λ (t - t0)) (a cos ω(t - t0) + b sin ω(t - t0))
// over the points with t >= t_from up to where |z| first exceeds z_max (the
// linear regime; t0 the first point), by GSL nonlinear least squares started
// from ω of the zero crossings and a, b of the linear fit at λ = 0. Unlike the
// envelope it needs no third extremum: a growing spiral that leaves the
// linear regime after one swing still has its rate. Throws with fewer than
// two zero crossings in the window (less than half a period) or when the fit
// does not converge. `omega`, if given, receives ω.
GrowthRate spiralGrowthRate(const std::vector<double>& t, const std::vector<double>& z, double t_from, double z_max,
                            double* omega = nullptr);

struct RateZero {
  double value = 0, err = 0;  // the parameter where λ = 0, and its standard error
  double below = 0, above = 0;  // bracket: the largest parameter with λ < 0 and the smallest with λ > 0 (if ordered so)
  bool bracketed = false;       // some λ < 0 and some λ > 0, with every λ < 0 below every λ > 0
  int points = 0;               // used in the fit
};

// The zero of λ(p): a straight line weighted by 1/err² through the `per_side`
// points nearest the bracket on each side (all points when nothing is
// bracketed: an extrapolation, flagged by `bracketed`), its root -α/β with
// the error propagated from the fit's covariance (scaled by χ²/dof when that
// exceeds 1). Needs at least two points with distinct p; throws otherwise.
RateZero rateZero(const std::vector<double>& p, const std::vector<double>& rate, const std::vector<double>& err,
                  int per_side = 2);

}  // namespace softpair::analysis
