#include "analysis/fit.hpp"

#include <gsl/gsl_blas.h>

#include <gsl/gsl_fit.h>

#include <cmath>
#include <stdexcept>

namespace softpair::analysis {

LinearFit fitLinear(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fitLinear needs >= 2 (x, y) pairs");
  LinearFit f{};
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &f.cov00, &f.cov01, &f.cov11, &f.sumsq);
  return f;
}

LinearFit fitExponential(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> ly(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!(y[i] > 0)) throw std::invalid_argument("fitExponential needs positive values");
    ly[i] = std::log(y[i]);
  }
  return fitLinear(t, ly);
}

double observedOrder(const std::vector<double>& h, const std::vector<double>& e) {
  std::vector<double> lh(h.size()), le(e.size());
  for (std::size_t i = 0; i < h.size(); ++i) { lh[i] = std::log(h[i]); le[i] = std::log(e[i]); }
  return fitLinear(lh, le).slope;
}

NonlinearFit fitNonlinear(ResidualFunction f, JacobianFunction df, std::size_t n, void* data, const std::vector<double>& x0,
                          std::size_t max_iter, double xtol, double gtol, double ftol) {
  const std::size_t p = x0.size();
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = f;
  fdf.df = df;
  fdf.fvv = nullptr;  // no second derivatives (no geodesic acceleration)
  fdf.n = n;
  fdf.p = p;
  fdf.params = data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p);
  std::vector<double> start = x0;
  gsl_vector_view xv = gsl_vector_view_array(start.data(), p);
  gsl_multifit_nlinear_init(&xv.vector, &fdf, w);
  int info = 0;
  NonlinearFit fit;
  fit.status = gsl_multifit_nlinear_driver(max_iter, xtol, gtol, ftol, nullptr, nullptr, &info, w);
  fit.converged = fit.status == GSL_SUCCESS;
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  gsl_matrix* covar = gsl_matrix_alloc(p, p);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar);
  const gsl_vector* residual = gsl_multifit_nlinear_residual(w);
  gsl_blas_ddot(residual, residual, &fit.chisq);
  const double dof = double(n) - double(p);
  const double scale = dof > 0 ? std::sqrt(fit.chisq / dof) : 0;
  for (std::size_t i = 0; i < p; ++i) {
    fit.x.push_back(gsl_vector_get(x, i));
    fit.err.push_back(scale * std::sqrt(gsl_matrix_get(covar, i, i)));
  }
  gsl_matrix_free(covar);
  gsl_multifit_nlinear_free(w);
  return fit;
}

}  // namespace softpair::analysis
