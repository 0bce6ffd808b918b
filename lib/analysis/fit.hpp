#pragma once
// Least-squares fits used by the validation ladder and the figures (GSL).
#include <vector>

namespace softpair::analysis {

struct LinearFit {
  double intercept, slope;
  double cov00, cov01, cov11, sumsq;  // GSL covariance and residual sum of squares
};

// y = intercept + slope x (gsl_fit_linear). Throws on fewer than 2 points.
LinearFit fitLinear(const std::vector<double>& x, const std::vector<double>& y);

// Exponential decay y = A exp(-lambda t), fitted as a line in log y
// (every y must be > 0). Returns {log A, -lambda, ...}.
LinearFit fitExponential(const std::vector<double>& t, const std::vector<double>& y);

// Observed order of convergence from errors e at grid spacings h: slope of
// log e against log h (least squares over all points).
double observedOrder(const std::vector<double>& h, const std::vector<double>& e);

}  // namespace softpair::analysis
