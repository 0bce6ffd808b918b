#include "analysis/pair_approach.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/curve.hpp"
#include "analysis/fit.hpp"

namespace softpair::analysis {

double valueAt(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (t.empty() || t.size() != y.size()) throw std::invalid_argument("valueAt: series empty or of unequal lengths");
  return interpolate(Curve{t, y}, std::clamp(at, t.front(), t.back()));
}

std::vector<ApproachWindow> approachWindows(const std::vector<double>& t, const std::vector<double>& dx_abs_a,
                                            double range_a, const ApproachOptions& opt) {
  if (!(opt.window > 0) || !(opt.t_to > opt.t_from)) throw std::invalid_argument("approachWindows: window > 0 and t_to > t_from");
  std::vector<ApproachWindow> w;
  if (t.empty()) return w;
  for (int j = 0;; ++j) {
    const double ta = opt.t_from + j * opt.window, tb = ta + opt.window;
    if (tb > opt.t_to * (1 + 1e-12) || tb > t.back() * (1 + 1e-12)) break;
    const double da = valueAt(t, dx_abs_a, ta), db = valueAt(t, dx_abs_a, tb);
    if (da > range_a && db > range_a && db < da) w.push_back({ta, tb, 0.5 * (da + db), (da - db) / (tb - ta)});
  }
  return w;
}

bool apartAtBound(const std::vector<double>& t, const std::vector<double>& dx_abs_a, double range_a,
                  double last_window, const ApproachOptions& opt) {
  if (t.empty() || t.back() < (opt.t_from + opt.window) * (1 - 1e-12)) return false;
  const double end = std::min(t.back(), opt.t_to);
  for (std::size_t i = 0; i < t.size() && t[i] <= end * (1 + 1e-12); ++i)
    if (t[i] >= end - last_window && !(dx_abs_a[i] > range_a)) return false;
  return true;
}

ApproachLaw fitApproachLaw(const std::vector<ApproachWindow>& w, double ref_a) {
  ApproachLaw law;
  law.ref_a = ref_a;
  law.windows = int(w.size());
  if (w.size() < 3) return law;
  std::vector<double> x, y;
  for (const auto& e : w) x.push_back(e.dx_mid_a - ref_a), y.push_back(std::log(e.speed));
  const LinearFit f = fitLinear(x, y);  // ln v = ln v_ref - k (dx - ref)
  law.v_ref = std::exp(f.intercept);
  law.k = -f.slope;
  law.rms_ln = std::sqrt(f.sumsq / double(w.size()));
  law.fitted = true;
  return law;
}

double approachTime(const ApproachLaw& law, double from_a, double to_a) {
  if (!law.fitted) throw std::invalid_argument("approachTime: the law is not fitted");
  if (from_a <= to_a) return 0;
  if (std::fabs(law.k) * (from_a - to_a) < 1e-9) return (from_a - to_a) / law.v_ref;  // constant speed
  return (std::exp(law.k * (from_a - law.ref_a)) - std::exp(law.k * (to_a - law.ref_a))) / (law.k * law.v_ref);
}

double firstCrossing(const std::vector<double>& t, const std::vector<double>& dx_abs_a, double target_a, double t_after) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > t_after && dx_abs_a[i] <= target_a) return t[i];
  return -1;
}

}  // namespace softpair::analysis
