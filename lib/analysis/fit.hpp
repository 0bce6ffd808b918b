#pragma once
// Least-squares fits used by the validation ladder and the figures (GSL).
#include <vector>

#include <gsl/gsl_multifit_nlinear.h>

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

// GSL nonlinear least squares (trust region, Levenberg-Marquardt) of the
// residual f with Jacobian df over n points (`data` passed to both), with as
// many parameters as x0, from x0: the parameters, their standard errors
// scaled by the residual (sqrt(chisq / dof); 0 without degrees of freedom:
// the data carry no given uncertainty), the residual sum of squares and
// whether the driver converged.
struct NonlinearFit {
  std::vector<double> x, err;
  double chisq = 0;
  int status = 0;
  bool converged = false;
};
using ResidualFunction = int (*)(const gsl_vector*, void*, gsl_vector*);
using JacobianFunction = int (*)(const gsl_vector*, void*, gsl_matrix*);
NonlinearFit fitNonlinear(ResidualFunction f, JacobianFunction df, std::size_t n, void* data, const std::vector<double>& x0,
                          std::size_t max_iter, double xtol, double gtol, double ftol);

// Observed order of convergence from errors e at grid spacings h: slope of
// log e against log h (least squares over all points).
double observedOrder(const std::vector<double>& h, const std::vector<double>& e);

}  // namespace softpair::analysis
