#include "analysis/fit.hpp"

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

}  // namespace softpair::analysis
