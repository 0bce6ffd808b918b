#include "analysis/pair_dynamics_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/duct_pair_summary.hpp"
#include "analysis/pair_claims.hpp"
#include "io/json.hpp"

namespace softpair::analysis {

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

PairVary parsePairVary(const std::string& s) {
  if (s == "La") return PairVary::La;
  if (s == "z0") return PairVary::Z0;
  if (s == "dx0") return PairVary::Dx0;
  throw std::invalid_argument("--vary '" + s + "': one of La, z0, dx0");
}

PairClaimSet parsePairClaimSet(const std::string& s) {
  if (s == "varied") return PairClaimSet::Varied;
  if (s == "confinement") return PairClaimSet::Confinement;
  throw std::invalid_argument("--claims '" + s + "': one of varied, confinement");
}

namespace {

struct Single {
  std::string name;
  double la, z0_h, z_eq_h, t_end;
  bool settled;
  bool failed;  // a guard stopped it: its last window is no equilibrium
  std::array<double, 3> t_focus;
};

// A single capsule's lateral history z/h and where it ends (the last
// window's mean: the run's own stop rule decided whether it settled).
Single single(const run::RunRecord& r, const PairDynamicsOptions& opt) {
  const double h = 0.5 * r.scene.box[2];
  const auto& t = r.capsules.at(0).at("time");
  const auto& z = r.capsules.at(0).at("z");
  Curve c;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (c.x.empty() || t[i] > c.x.back()) c.x.push_back(t[i]), c.y.push_back(z[i] / h);
  std::ofstream dat(r.dir + "/lateral.dat");
  dat << "# " << r.name << ": t/t_ad, z/h (single capsule)\n";
  for (std::size_t i = 0; i < c.x.size(); ++i) dat << c.x[i] << " " << c.y[i] << "\n";
  if (!dat) throw std::runtime_error("cannot write " + r.dir + "/lateral.dat");
  Single s{r.name, r.scene.capsules[0].softness, r.scene.capsules[0].position[2] / h, 0, c.x.back(),
           !r.stop_reason.empty(), !r.failure.empty(), {NAN, NAN, NAN}};
  double sum = 0, m = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (c.x[i] >= c.x.back() - r.scene.stop_window) sum += c.y[i], ++m;
  s.z_eq_h = sum / m;
  for (std::size_t k = 0; k < 3; ++k) s.t_focus[k] = focusingTime(c, s.z_eq_h, opt.focus_tol_a[k] / h);
  return s;
}

std::string triple(const std::array<double, 3>& v) {
  return "[" + jsonNumber(v[0]) + ", " + jsonNumber(v[1]) + ", " + jsonNumber(v[2]) + "]";
}

}  // namespace

PairDynamicsSummary summarisePairDynamics(const std::vector<run::RunRecord>& runs, PairVary vary,
                                          const PairDynamicsOptions& opt, PairClaimSet claim_set) {
  PairDynamicsSummary out;
  std::vector<Single> singles;
  struct Pair {
    const run::RunRecord* r;
    DuctPairOutcome o;
    PairDynamics d;
  };
  std::vector<Pair> pairs;
  for (const auto& r : runs) {
    out.failed += !r.failure.empty();
    if (r.scene.capsules.size() == 1) {
      singles.push_back(single(r, opt));
      continue;
    }
    Pair p{&r, pairStart(r), {}};
    const PairSeries series = pairSeries(r);
    const PairCriteria crit = runPairCriteria(r);
    p.d = pairDynamics(series, crit, ranWholeLength(r), opt);
    p.o.c = p.d.c;  // classified once, by pairDynamics
    writePairTimeSeries(r, series, p.d.c, crit);
    pairs.push_back(p);
  }
  out.pairs = int(pairs.size());
  out.singles = int(singles.size());
  const auto key = [&](const Pair& p) {
    return vary == PairVary::La ? p.o.la : vary == PairVary::Z0 ? p.o.z0_lead_h : p.o.dx0_a;
  };
  std::sort(pairs.begin(), pairs.end(), [&](const Pair& a, const Pair& b) { return key(a) < key(b); });
  const auto match = [&](const Pair& p) -> const Single* {  // the single at the leading capsule's La and z0
    for (const auto& s : singles)
      if (s.la == p.o.la && std::fabs(s.z0_h - p.o.z0_lead_h) < 1e-6) return &s;
    return nullptr;
  };
  const char* vname = vary == PairVary::La ? "La" : vary == PairVary::Z0 ? "z0_lead_h" : "dx0_a";
  std::ostringstream o, t;
  o << "{\"paper\": \"Owen & Krueger 2022, sections 4.3-4.5, Figs. 9-19\", \"varied\": " << jsonString(vname)
    << ", \"units\": \"z in h from the mid-plane, dx in a, t in t_ad = a / U_max, Omega and gamma per t_ad\""
    << ", \"focus_tolerances_a\": " << triple(opt.focus_tol_a) << ", \"min_swing_a\": " << jsonNumber(opt.min_swing_a)
    << ", \"skip_periods\": " << jsonNumber(opt.skip_periods) << ",\n \"pairs\": [";
  t << "# " << vname
    << ", La, dx0/a, z0_lead/h, z0_lag/h, stable (1) / partially (2) / scattered or undecided (0), z_lead_eq/h, "
       "z_lag_eq/h, dx_eq/a, t_ax, Omega, Omega_err, Omega_fft, gamma, gamma_err, first swing/a, t_focus_lat "
       "(3 tolerances), t_focus_ax (3), single z_eq/h (NaN: none), single t_focus_lat (middle tolerance), name; "
       "runs a guard stopped are left out (summary.json lists them)\n";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    const auto& d = p.d;
    out.stable += d.settled;
    const Single* s = match(p);
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(p.r->name) << ", \"La\": " << jsonNumber(p.o.la)
      << ", \"dx0_a\": " << jsonNumber(p.o.dx0_a) << ", \"z0_lead_h\": " << jsonNumber(p.o.z0_lead_h)
      << ", \"z0_lag_h\": " << jsonNumber(p.o.z0_lag_h) << ", " << run::provenanceJson(*p.r)
      << ", \"status\": " << jsonString(p.r->status) << ", \"failure\": " << jsonString(p.r->failure)
      << ",\n   \"type\": " << jsonString(name(d.c.type)) << ", \"stability\": "
      << (d.c.stability == PairStability::None ? "null" : jsonString(name(d.c.stability)))
      << ", \"settled\": " << jsonBool(d.settled) << ", \"z_lead_eq_h\": " << jsonNumber(d.z_lead_eq_h)
      << ", \"z_lag_eq_h\": " << jsonNumber(d.z_lag_eq_h) << ", \"dx_eq_a\": " << jsonNumber(d.dx_eq_a)
      << ", \"t_ax\": " << jsonNumber(d.t_ax) << ", \"first_swing_a\": " << jsonNumber(d.first_swing_a)
      << ", \"extrema\": " << d.extrema;
    if (d.has_frequency)
      o << ", \"Omega\": " << jsonNumber(d.omega.omega) << ", \"Omega_err\": " << jsonNumber(d.omega.omega_err)
        << ", \"Omega_periods\": " << d.omega.periods << ", \"Omega_fft\": " << jsonNumber(d.omega.omega_fft);
    if (d.has_damping)
      o << ", \"gamma\": " << jsonNumber(d.damping.gamma) << ", \"gamma_err\": " << jsonNumber(d.damping.gamma_err)
        << ", \"damping_fit\": {\"A\": " << jsonNumber(d.damping.amplitude) << ", \"t0\": " << jsonNumber(d.damping.t0)
        << ", \"dx_eq_a\": " << jsonNumber(d.damping.y_eq) << ", \"points\": " << d.damping.points
        << ", \"rms_residual_a\": " << jsonNumber(d.damping.rms_residual) << ", \"converged\": "
        << jsonBool(d.damping.converged) << "}";
    o << ", \"t_focus_lateral\": " << triple(d.t_focus_lateral) << ", \"t_focus_axial\": " << triple(d.t_focus_axial);
    if (s)
      o << ",\n   \"single\": {\"name\": " << jsonString(s->name) << ", \"z_eq_h\": " << jsonNumber(s->z_eq_h)
        << ", \"settled\": " << jsonBool(s->settled) << ", \"t_end\": " << jsonNumber(s->t_end)
        << ", \"t_focus_lateral\": " << triple(s->t_focus) << "}";
    o << "}";
    // The table feeds the plots: a run a guard stopped has no equilibrium to
    // draw (summary.json keeps it, with its failure).
    if (p.o.failed) continue;
    const int st = d.c.stability == PairStability::Stable ? 1 : d.c.stability == PairStability::PartiallyStable ? 2 : 0;
    t << key(p) << " " << p.o.la << " " << p.o.dx0_a << " " << p.o.z0_lead_h << " " << p.o.z0_lag_h << " " << st << " "
      << d.z_lead_eq_h << " " << d.z_lag_eq_h << " " << d.dx_eq_a << " " << jsonNumber(d.t_ax) << " "
      << (d.has_frequency ? jsonNumber(d.omega.omega) : "NaN") << " "
      << (d.has_frequency ? jsonNumber(d.omega.omega_err) : "NaN") << " "
      << (d.has_frequency ? jsonNumber(d.omega.omega_fft) : "NaN") << " "
      << (d.has_damping ? jsonNumber(d.damping.gamma) : "NaN") << " "
      << (d.has_damping ? jsonNumber(d.damping.gamma_err) : "NaN") << " " << jsonNumber(d.first_swing_a);
    for (double v : d.t_focus_lateral) t << " " << jsonNumber(v);
    for (double v : d.t_focus_axial) t << " " << jsonNumber(v);
    t << " " << (s ? jsonNumber(s->z_eq_h) : "NaN") << " " << (s ? jsonNumber(s->t_focus[1]) : "NaN") << " "
      << p.r->name << "\n";
  }
  o << "],\n \"singles\": [";
  for (std::size_t i = 0; i < singles.size(); ++i) {
    const auto& s = singles[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(s.name) << ", \"La\": " << jsonNumber(s.la)
      << ", \"z0_h\": " << jsonNumber(s.z0_h) << ", \"z_eq_h\": " << jsonNumber(s.z_eq_h)
      << ", \"settled\": " << jsonBool(s.settled) << ", \"t_end\": " << jsonNumber(s.t_end)
      << ", \"t_focus_lateral\": " << triple(s.t_focus) << "}";
  }
  o << "],\n \"paper_statements\": [";
  {
    // Runs a guard stopped (a folded membrane) are reported above but judge
    // no statement: what they did last is the failure, not an equilibrium.
    std::vector<PairSetRow> rows;
    for (const auto& p : pairs) {
      if (p.o.failed) continue;
      PairSetRow r;
      r.la = p.o.la, r.dx0_a = p.o.dx0_a, r.z0_lead_h = p.o.z0_lead_h, r.z0_lag_h = p.o.z0_lag_h, r.d = p.d;
      if (const Single* sg = match(p)) r.has_single = true, r.single_z_eq_h = sg->z_eq_h;
      rows.push_back(r);
    }
    std::vector<SingleRow> srows;
    for (const auto& sg : singles)
      if (!sg.failed) srows.push_back({sg.la, sg.z0_h, sg.z_eq_h, sg.settled});
    const auto claims = claim_set == PairClaimSet::Confinement ? claimsAtWeakConfinement(rows, srows)
                        : vary == PairVary::La ? claimsAgainstLa(rows, srows)
                        : vary == PairVary::Dx0 ? claimsAgainstDx0(rows)
                                                : claimsAgainstZ0(rows);
    for (std::size_t i = 0; i < claims.size(); ++i)
      o << (i ? ",\n  " : "\n  ") << "{\"claim\": " << jsonString(claims[i].claim) << ", \"paper\": " << jsonString(claims[i].paper)
        << ", \"ours\": " << jsonString(claims[i].ours) << ", \"agrees\": " << jsonBool(claims[i].agrees)
        << ", \"evaluated\": " << jsonBool(claims[i].evaluated) << ", \"rule\": " << jsonString(claims[i].rule) << "}";
  }
  o << "],\n \"pairs_total\": " << out.pairs << ", \"singles_total\": " << out.singles << ", \"stable\": " << out.stable
    << ", \"failed\": " << out.failed << "}\n";
  // "NaN" in the table: gnuplot skips it; jsonNumber writes null for non-finite values
  std::string table = t.str();
  for (std::size_t pos; (pos = table.find("null")) != std::string::npos;) table.replace(pos, 4, "NaN");
  out.json = o.str();
  out.table = table;
  return out;
}

}  // namespace softpair::analysis
