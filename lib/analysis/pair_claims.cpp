#include "analysis/pair_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace softpair::analysis {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

PaperClaim claim(std::string what, std::string paper, std::string ours, bool agrees, std::string rule) {
  return {std::move(what), std::move(paper), std::move(ours), std::move(rule), agrees, true};
}
PaperClaim missing(std::string what, std::string paper, std::string why) {
  PaperClaim c{std::move(what), std::move(paper), "not evaluated: " + why, "", false, false};
  return c;
}

bool centred(double z) { return std::fabs(z) < kCentrelineTolH; }

std::vector<const PairSetRow*> sortedBy(const std::vector<PairSetRow>& v, double PairSetRow::*key) {
  std::vector<const PairSetRow*> out;
  for (const auto& r : v) out.push_back(&r);
  std::sort(out.begin(), out.end(), [&](const PairSetRow* a, const PairSetRow* b) { return a->*key < b->*key; });
  return out;
}

// The bracket (lo, hi] of La between the last centred and the first
// off-centre case, given (La, centred) sorted by La; NaN where it does not
// exist or is not a single switch.
std::pair<double, double> bracket(const std::vector<std::pair<double, bool>>& v, bool* single_switch) {
  double lo = NAN, hi = NAN;
  int switches = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i - 1].second != v[i].second) {
      ++switches;
      if (v[i - 1].second && !v[i].second) lo = v[i - 1].first, hi = v[i].first;
    }
  *single_switch = switches == 1;
  return {lo, hi};
}

double spread(const std::vector<double>& v) {  // (max - min) / mean
  if (v.size() < 2) return NAN;
  const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  return (*mx - *mn) / mean;
}

}  // namespace

double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) return NAN;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
      for (std::size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * double(i + j) + 1;
      i = j + 1;
    }
    return r;
  };
  const auto rx = ranks(x), ry = ranks(y);
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / double(n), my = std::accumulate(ry.begin(), ry.end(), 0.0) / double(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) sxy += (rx[i] - mx) * (ry[i] - my), sxx += (rx[i] - mx) * (rx[i] - mx), syy += (ry[i] - my) * (ry[i] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : NAN;
}

std::vector<PaperClaim> claimsAgainstLa(const std::vector<PairSetRow>& pairs, const std::vector<SingleRow>& singles) {
  std::vector<PaperClaim> out;
  const auto rows = sortedBy(pairs, &PairSetRow::la);
  // 1. La_cr of the single capsule, 3. of the pair.
  std::vector<SingleRow> s(singles);
  std::sort(s.begin(), s.end(), [](const SingleRow& a, const SingleRow& b) { return a.la < b.la; });
  std::vector<std::pair<double, bool>> sc, pc;
  for (const auto& r : s) sc.push_back({r.la, centred(r.z_eq_h)});
  for (const auto* r : rows) pc.push_back({r->la, centred(r->d.z_lead_eq_h) && centred(r->d.z_lag_eq_h)});
  bool one = false;
  const auto [slo, shi] = bracket(sc, &one);
  if (sc.size() < 2) out.push_back(missing("single-capsule critical La (centreline below, off-centre above)", "about 18", "fewer than two single capsules"));
  else
    out.push_back(claim("single-capsule critical La (centreline below, off-centre above)", "about 18",
                        "between " + num(slo) + " and " + num(shi) + (one ? "" : " (not a single switch)"),
                        one && slo <= 18 && 18 <= shi, "18 in [La_centred, La_off-centre], one switch, |z_eq| < 0.05h = centred"));
  const auto [plo, phi] = bracket(pc, &one);
  out.push_back(claim("pair critical La at chi = 0.4", "about 15", "between " + num(plo) + " and " + num(phi) + (one ? "" : " (not a single switch)"),
                      one && plo <= 15 && 15 <= phi, "15 in [La_centred, La_off-centre] for both capsules of the pair"));
  // 2. pairs at La = 17 and 18 off-centre
  {
    std::string ours;
    bool ok = true;
    int found = 0;
    for (const auto* r : rows)
      if (r->la == 17 || r->la == 18) {
        ++found;
        const bool off = !centred(r->d.z_lead_eq_h) && !centred(r->d.z_lag_eq_h);
        ok = ok && off;
        ours += "La " + num(r->la) + ": z_eq " + num(r->d.z_lead_eq_h) + "h, " + num(r->d.z_lag_eq_h) + "h; ";
      }
    if (found < 2) out.push_back(missing("pairs at La = 17 and 18 settle off-centre", "yes", "no pair at La = 17 or 18"));
    else out.push_back(claim("pairs at La = 17 and 18 settle off-centre", "yes", ours, ok, "|z_eq| >= 0.05h for both capsules"));
  }
  // 4. stable only off-centre on opposite sides; 5. partially stable only on the centreline
  {
    int stable = 0, stable_ok = 0, partial = 0, partial_ok = 0;
    for (const auto* r : rows) {
      if (r->d.c.stability == PairStability::Stable) {
        ++stable;
        stable_ok += !centred(r->d.z_lead_eq_h) && !centred(r->d.z_lag_eq_h) && r->d.z_lead_eq_h * r->d.z_lag_eq_h < 0;
      } else if (r->d.c.stability == PairStability::PartiallyStable) {
        ++partial;
        partial_ok += centred(r->d.z_lead_eq_h) && centred(r->d.z_lag_eq_h);
      }
    }
    out.push_back(claim("stable pairs only off-centre, on opposite sides", "all", num(stable_ok) + " of " + num(stable) + " stable pairs",
                        stable > 0 && stable_ok == stable, "every stable pair: both |z_eq| >= 0.05h and z_lead z_lag < 0"));
    out.push_back(claim("partially stable pairs only on the centreline", "all", num(partial_ok) + " of " + num(partial) + " partially stable pairs",
                        partial > 0 && partial_ok == partial, "every partially stable pair: both |z_eq| < 0.05h (none: not shown)"));
  }
  // 6. lagging slightly farther than leading; 7. both farther than the single, less so as La grows
  {
    int n = 0, lag_out = 0, both_out = 0;
    std::vector<double> la, diff;
    for (const auto* r : rows)
      if (r->d.c.stability == PairStability::Stable && !centred(r->d.z_lead_eq_h)) {
        ++n;
        lag_out += std::fabs(r->d.z_lag_eq_h) > std::fabs(r->d.z_lead_eq_h);
        if (r->has_single) {
          both_out += std::fabs(r->d.z_lead_eq_h) > std::fabs(r->single_z_eq_h) && std::fabs(r->d.z_lag_eq_h) > std::fabs(r->single_z_eq_h);
          la.push_back(r->la);
          diff.push_back(std::fabs(r->d.z_lead_eq_h) - std::fabs(r->single_z_eq_h));
        }
      }
    out.push_back(claim("the lagging capsule slightly farther from the centre than the leading one", "yes",
                        num(lag_out) + " of " + num(n) + " stable off-centre pairs", n > 0 && lag_out == n, "|z_lag_eq| > |z_lead_eq| in every one"));
    const double rho = rankCorrelation(la, diff);
    out.push_back(claim("both capsules of a pair farther from the centre than the single capsule, less so as La grows", "yes",
                        num(both_out) + " of " + num(double(la.size())) + " farther; rank correlation of the difference with La " + num(rho),
                        !la.empty() && both_out == int(la.size()) && rho < 0, "both farther in every pair with its single capsule, and the difference falling with La (Spearman < 0)"));
  }
  // 8. smallest stable axial distance
  {
    double m = INFINITY;
    for (const auto* r : rows)
      if (r->d.c.stability == PairStability::Stable) m = std::min(m, std::fabs(r->d.dx_eq_a));
    out.push_back(claim("smallest stable axial distance", "about 2.4a", num(m) + "a", std::fabs(m - 2.4) <= 0.2, "within 0.2a"));
  }
  // 9. Omega with La; 10. gamma with La
  {
    std::vector<double> la, om, la_g, ga;
    for (const auto* r : rows) {
      if (r->d.has_frequency) la.push_back(r->la), om.push_back(r->d.omega.omega);
      if (r->d.has_damping) la_g.push_back(r->la), ga.push_back(r->d.damping.gamma);
    }
    if (om.size() < 3) out.push_back(missing("Omega grows with La up to about 60, flat beyond; softest about half the stiffest", "yes", "fewer than 3 pairs with a frequency"));
    else {
      std::vector<double> lo_la, lo_om, hi_om;
      for (std::size_t i = 0; i < la.size(); ++i) {
        if (la[i] <= 60) lo_la.push_back(la[i]), lo_om.push_back(om[i]);
        if (la[i] >= 60) hi_om.push_back(om[i]);
      }
      const double rho = rankCorrelation(lo_la, lo_om), flat = spread(hi_om), ratio = om.front() / om.back();
      out.push_back(claim("Omega grows with La up to about 60, flat beyond; softest about half the stiffest", "yes; ratio about 0.5",
                          "rank correlation up to 60: " + num(rho) + ", spread beyond: " + num(flat) + ", softest/stiffest: " + num(ratio),
                          rho > 0.7 && (!(flat == flat) || flat < 0.1) && ratio > 0.4 && ratio < 0.6,
                          "Spearman > 0.7 up to La 60, (max - min)/mean < 0.1 from 60 on, ratio in [0.4, 0.6]"));
    }
    if (ga.size() < 3) out.push_back(missing("gamma grows with La without a plateau", "yes", "fewer than 3 pairs with a damping fit"));
    else {
      const double rho = rankCorrelation(la_g, ga);
      out.push_back(claim("gamma grows with La without a plateau", "yes", "rank correlation with La " + num(rho) + ", gamma(stiffest)/gamma(next) " + num(ga.back() / ga[ga.size() - 2]),
                          rho > 0.7 && ga.back() > ga[ga.size() - 2], "Spearman > 0.7 and still rising at the stiffest"));
    }
  }
  // 11. lateral focusing before axial
  {
    int n = 0, before = 0;
    for (const auto* r : rows)
      if (r->d.c.stability == PairStability::Stable && std::isfinite(r->d.t_focus_lateral[1]) && std::isfinite(r->d.t_focus_axial[1])) {
        ++n;
        before += r->d.t_focus_lateral[1] < r->d.t_focus_axial[1];
      }
    out.push_back(claim("lateral focusing before axial (tolerance 0.05a = 0.02h)", "yes", num(before) + " of " + num(n) + " stable pairs",
                        n > 0 && before == n, "t_focus lateral < t_focus axial in every stable pair"));
  }
  return out;
}

std::vector<PaperClaim> claimsAgainstDx0(const std::vector<PairSetRow>& pairs) {
  std::vector<PaperClaim> out;
  const auto rows = sortedBy(pairs, &PairSetRow::dx0_a);
  std::vector<double> x, t;
  for (const auto* r : rows)
    if (std::isfinite(r->d.t_ax) && r->d.t_ax > 0) x.push_back(r->dx0_a), t.push_back(r->d.t_ax);
  if (x.size() < 3) out.push_back(missing("t_ax / t_ad grows as exp(k dx0 / a)", "k = 0.85", "fewer than 3 pairs reached a first minimum"));
  else {
    const auto law = fitExponentialLaw(x, t);
    out.push_back(claim("t_ax / t_ad grows as exp(k dx0 / a)", "k = 0.85", "k = " + num(law.rate) + " +- " + num(law.rate_err) + " (" + num(double(law.points)) + " pairs)",
                        std::fabs(law.rate - 0.85) <= std::max(2 * law.rate_err, 0.085), "|k - 0.85| within twice its standard error or 10 %"));
  }
  {
    std::vector<double> below, above;
    double at7 = NAN;
    for (const auto* r : rows) {
      if (!std::isfinite(r->d.first_swing_a)) continue;
      if (r->dx0_a <= 7) below.push_back(r->d.first_swing_a);
      if (r->dx0_a >= 7) above.push_back(r->d.first_swing_a);
      if (r->dx0_a == 7) at7 = r->d.first_swing_a;
    }
    bool grows = below.size() >= 2;
    for (std::size_t i = 1; i < below.size(); ++i) grows = grows && below[i] >= below[i - 1];
    const double flat = spread(above);
    out.push_back(claim("oscillation amplitudes grow with dx0 up to about 7a, then constant", "yes",
                        "first swings up to 7a non-decreasing: " + std::string(grows ? "yes" : "no") + ", spread from 7a on: " + num(flat) + " (at 7a: " + num(at7) + "a)",
                        grows && std::isfinite(flat) && flat < 0.1, "non-decreasing up to 7a, (max - min)/mean < 0.1 from 7a on"));
  }
  std::vector<double> om, ga;
  for (const auto* r : rows) {
    if (r->d.has_frequency) om.push_back(r->d.omega.omega);
    if (r->d.has_damping) ga.push_back(r->d.damping.gamma);
  }
  out.push_back(claim("Omega and gamma nearly independent of dx0", "yes", "spread Omega " + num(spread(om)) + ", gamma " + num(spread(ga)),
                      spread(om) < 0.1 && spread(ga) < 0.2, "(max - min)/mean below 0.1 (Omega) and 0.2 (gamma)"));
  {
    std::vector<double> d, f;
    for (const auto* r : rows)
      if (std::isfinite(r->d.t_focus_axial[1])) d.push_back(r->dx0_a), f.push_back(r->d.t_focus_axial[1]);
    double slope_lo = NAN, slope_hi = NAN;
    {
      std::vector<double> xl, yl, xh, yh;
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (d[i] <= 9) xl.push_back(d[i]), yl.push_back(f[i]);
        if (d[i] >= 9) xh.push_back(d[i]), yh.push_back(f[i]);
      }
      if (xl.size() >= 2) slope_lo = (yl.back() - yl.front()) / (xl.back() - xl.front());
      if (xh.size() >= 2) slope_hi = (yh.back() - yh.front()) / (xh.back() - xh.front());
    }
    out.push_back(claim("focusing times grow with dx0, steeply beyond 9a", "yes",
                        "axial focusing (0.05a) slope up to 9a " + num(slope_lo) + ", beyond " + num(slope_hi) + " t_ad per a",
                        slope_lo > 0 && slope_hi > 2 * slope_lo, "positive, and beyond 9a at least twice the slope below"));
  }
  return out;
}

std::vector<PaperClaim> claimsAtWeakConfinement(const std::vector<PairSetRow>& pairs, const std::vector<SingleRow>& singles) {
  std::vector<PaperClaim> out;
  const std::string what = "pairs from every dx0 migrate off-centre and form stable pairs";
  const std::string rule = "every pair stable, both |z_eq| >= " + num(kCentrelineTolH) + "h, on opposite sides";
  if (pairs.size() < 2) {
    out.push_back(missing(what, "yes", "fewer than 2 pairs finished"));
  } else {
    bool all = true;
    std::string ours;
    for (const auto* r : sortedBy(pairs, &PairSetRow::dx0_a)) {
      const bool stable = r->d.c.stability == PairStability::Stable;
      const bool off = !centred(r->d.z_lead_eq_h) && !centred(r->d.z_lag_eq_h) && r->d.z_lead_eq_h * r->d.z_lag_eq_h < 0;
      all = all && stable && off;
      ours += (ours.empty() ? "" : "; ") + std::string("dx0 ") + num(r->dx0_a) + "a: " +
              (r->d.c.stability == PairStability::None ? "not captured" : name(r->d.c.stability)) + ", z_eq " +
              num(r->d.z_lead_eq_h) + "h / " + num(r->d.z_lag_eq_h) + "h, dx_eq " + num(r->d.dx_eq_a) + "a";
    }
    out.push_back(claim(what, "yes", ours, all, rule));
  }
  const std::string swhat = "the single capsule settles off-centre";
  const bool unsettled = std::any_of(singles.begin(), singles.end(), [](const SingleRow& s) { return !s.settled; });
  if (singles.empty()) {
    out.push_back(missing(swhat, "yes (expected)", "no single capsule finished"));
  } else if (unsettled) {  // still moving at its bound: where it settles is not known
    std::string where;
    for (const auto& s : singles) where += (where.empty() ? "" : "; ") + std::string("z ") + num(s.z_eq_h) + "h";
    out.push_back(missing(swhat, "yes (expected)", "a single capsule had not settled at its bound (" + where + ")"));
  } else {
    bool all = true;
    std::string ours;
    for (const auto& s : singles) {
      all = all && !centred(s.z_eq_h);
      ours += (ours.empty() ? "" : "; ") + std::string("z_eq ") + num(s.z_eq_h) + "h (from " + num(s.z0_h) + "h)";
    }
    out.push_back(claim(swhat, "yes (expected)", ours, all, "|z_eq| >= " + num(kCentrelineTolH) + "h"));
  }
  return out;
}

std::vector<PaperClaim> claimsAgainstZ0(const std::vector<PairSetRow>& pairs) {
  std::vector<PaperClaim> out;
  const auto rows = sortedBy(pairs, &PairSetRow::z0_lead_h);
  std::vector<double> z, dx, om, ga, dz, tf;
  for (const auto* r : rows) {
    if (r->d.c.stability != PairStability::Stable) continue;
    z.push_back(0.5 * (std::fabs(r->d.z_lead_eq_h) + std::fabs(r->d.z_lag_eq_h)));
    dx.push_back(std::fabs(r->d.dx_eq_a));
    if (r->d.has_frequency) om.push_back(r->d.omega.omega);
    if (r->d.has_damping) ga.push_back(r->d.damping.gamma);
  }
  const auto mean = [](const std::vector<double>& v) { return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); };
  const double zeq = mean(z);
  out.push_back(claim("La = 90: z_eq about 0.3h", "0.3h", num(zeq) + "h (mean of " + num(double(z.size())) + " stable pairs)", std::fabs(zeq - 0.3) <= 0.03, "within 0.03h"));
  out.push_back(claim("La = 90: dx_eq about 3a", "3a", num(mean(dx)) + "a", std::fabs(mean(dx) - 3) <= 0.2, "within 0.2a"));
  out.push_back(claim("Omega and gamma nearly independent of z0", "yes", "spread Omega " + num(spread(om)) + ", gamma " + num(spread(ga)),
                      spread(om) < 0.1 && spread(ga) < 0.2, "(max - min)/mean below 0.1 (Omega) and 0.2 (gamma)"));
  for (const auto* r : rows)
    if (std::isfinite(r->d.t_focus_lateral[1])) dz.push_back(std::fabs(r->z0_lead_h - zeq)), tf.push_back(r->d.t_focus_lateral[1]);
  const double rho = rankCorrelation(dz, tf);
  out.push_back(claim("focusing times grow with |z0 - z_eq|", "yes", "rank correlation " + num(rho) + " over " + num(double(dz.size())) + " pairs",
                      rho > 0.7, "Spearman of lateral focusing time (0.02h) against |z0 - z_eq| above 0.7"));
  return out;
}

}  // namespace softpair::analysis
