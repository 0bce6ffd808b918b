#include "analysis/duct_pair_summary.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "analysis/outline.hpp"
#include "analysis/pair_approach.hpp"
#include "io/hdf5_series.hpp"
#include "io/json.hpp"
#include "run/stop_rule.hpp"

namespace softpair::analysis {

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

namespace {


void checkPairRun(const run::RunRecord& r) {
  if (r.scene.kind != scene::Kind::Duct) throw std::runtime_error(r.dir + ": not a duct run");
  if (r.scene.capsules.size() != 2 || r.capsules.size() != 2)
    throw std::runtime_error(r.dir + ": a pair run has exactly two capsules");
}

double hOverA(const run::RunRecord& r) { return 0.5 * r.scene.box[2]; }

// Which scene capsule leads: the one farther downstream at the start.
std::size_t leader(const run::RunRecord& r) {
  const auto& p0 = r.scene.capsules[0].position;
  const auto& p1 = r.scene.capsules[1].position;
  if (p0[0] == p1[0]) throw std::runtime_error(r.dir + ": the two capsules start at the same x");
  return p0[0] > p1[0] ? 0 : 1;
}

double maxVolumeDrift(const run::RunRecord& r) {
  double m = 0;
  for (std::size_t k = 0; k < r.capsules.size(); ++k)
    for (double v : run::seriesColumn(r, k, "volume_rel")) m = std::max(m, std::fabs(v - 1));
  return m;
}

// With numerics.inverted_elements = "count" the series has inverted_max and
// inverted_step_fraction per output interval: over the run, the most inverted
// elements at one step (either capsule) and the larger of the two capsules'
// shares of steps with any (the intervals are equal but for the last).
// Empty for runs without the columns.
std::string invertedJson(const run::RunRecord& r) {
  if (r.capsules.empty() || !r.capsules[0].count("inverted_max")) return "";
  double most = 0, frac = 0;
  for (std::size_t k = 0; k < r.capsules.size(); ++k) {
    for (double v : run::seriesColumn(r, k, "inverted_max")) most = std::max(most, v);
    const auto& f = run::seriesColumn(r, k, "inverted_step_fraction");
    double sum = 0;
    for (std::size_t i = 1; i < f.size(); ++i) sum += f[i];  // row 0 is the start: no interval
    if (f.size() > 1) frac = std::max(frac, sum / double(f.size() - 1));
  }
  return ", \"inverted_elements\": {\"max\": " + jsonNumber(most) + ", \"step_fraction\": " + jsonNumber(frac) + "}";
}

std::string stabilityJson(PairStability s) { return s == PairStability::None ? "null" : jsonString(name(s)); }

// The paper's statement, our number and whether they agree.
// `ours` is JSON (a number, or a string naming what the judgement stands on);
// a claim the runs cannot judge yet is written with "evaluated": false.
std::string claim(const std::string& what, const std::string& paper, const std::string& ours, bool agrees,
                  const std::string& rule, bool evaluated = true) {
  return "{\"claim\": " + jsonString(what) + ", \"paper\": " + jsonString(paper) + ", \"ours\": " + ours +
         ", \"agrees\": " + (evaluated ? jsonBool(agrees) : std::string("null")) + ", \"rule\": " + jsonString(rule) +
         (evaluated ? "" : ", \"evaluated\": false") + "}";
}

// "La 10: 0.58, La 100: 0.4" (values to three digits).
std::string listed(const std::string& label, const std::vector<std::pair<double, double>>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i)
    o << (i ? ", " : "") << label << " " << v[i].first << ": " << std::setprecision(3) << v[i].second << std::setprecision(6);
  return o.str();
}

// Resolutions given to a few digits: equal on a grid far finer than that.
bool sameA(double x, double y) { return std::llround(x * 1e6) == std::llround(y * 1e6); }

}  // namespace

PairCriteria runPairCriteria(const run::RunRecord& r) { return run::pairCriteria(r.scene); }

PairSeries pairSeries(const run::RunRecord& r) {
  checkPairRun(r);
  const std::size_t lead = leader(r), lag = 1 - lead;
  const double h = hOverA(r);
  const auto& t0 = run::seriesColumn(r, lead, "time");
  const auto& t1 = run::seriesColumn(r, lag, "time");
  if (t0.size() != t1.size()) throw std::runtime_error(r.dir + ": the two capsule series differ in length");
  const auto& xl = run::seriesColumn(r, lead, "x");
  const auto& zl = run::seriesColumn(r, lead, "z");
  const auto& xg = run::seriesColumn(r, lag, "x");
  const auto& zg = run::seriesColumn(r, lag, "z");
  PairSeries s;
  for (std::size_t i = 0; i < t0.size(); ++i) {
    if (!s.t.empty() && t0[i] <= s.t.back()) continue;  // a resumed run may repeat its last output
    s.t.push_back(t0[i]);
    s.x_lead_a.push_back(xl[i]);
    s.x_lag_a.push_back(xg[i]);
    s.z_lead_h.push_back(zl[i] / h);
    s.z_lag_h.push_back(zg[i] / h);
  }
  return s;
}

bool ranWholeLength(const run::RunRecord& r) { return r.status == "finished" && r.stop_reason.empty(); }

DuctPairOutcome pairStart(const run::RunRecord& r) {
  checkPairRun(r);
  const std::size_t lead = leader(r), lag = 1 - lead;
  const auto& cl = r.scene.capsules[lead];
  const auto& cg = r.scene.capsules[lag];
  DuctPairOutcome o;
  o.name = r.name;
  o.la = cl.softness;
  if (cg.softness != cl.softness) throw std::runtime_error(r.dir + ": the pair is not homogeneous (La differs)");
  o.dx0_a = cl.position[0] - cg.position[0];
  o.z0_lead_h = cl.position[2] / hOverA(r);
  o.z0_lag_h = cg.position[2] / hOverA(r);
  o.a = r.scene.a;
  o.mach = r.derived.mach;
  o.failed = !r.failure.empty();
  return o;
}

DuctPairOutcome pairOutcome(const run::RunRecord& r, const PairSeries& s) {
  DuctPairOutcome o = pairStart(r);
  const PairCriteria crit = runPairCriteria(r);
  o.settle_speed_a = crit.settle_speed_a;
  o.settle_window = crit.settle_window;
  o.c = classifyPair(s, crit, ranWholeLength(r));
  return o;
}

DuctPairOutcome pairOutcome(const run::RunRecord& r) { return pairOutcome(r, pairSeries(r)); }

std::vector<double> writePairOutlines(const run::RunRecord& r, int snapshots) {
  checkPairRun(r);
  if (snapshots < 1) throw std::invalid_argument("outlines: at least one snapshot");
  const auto file = io::Hdf5File::openReadOnly(r.dir + "/series.h5");
  const std::size_t lead = leader(r);
  const auto ml = io::readMeshSeries(file, "capsule" + std::to_string(lead));
  const auto mg = io::readMeshSeries(file, "capsule" + std::to_string(1 - lead));
  const std::size_t n = std::min(ml.time.size(), mg.time.size());
  if (n == 0) throw std::runtime_error(r.dir + ": empty mesh series (run.mesh_every)");
  const double a = r.scene.a;
  const double cz = 0.5 * double(r.derived.nodes[2] - 1);
  const auto centroid = [](const std::vector<std::array<double, 3>>& x) {
    std::array<double, 3> c{0, 0, 0};
    for (const auto& p : x)
      for (int k = 0; k < 3; ++k) c[std::size_t(k)] += p[std::size_t(k)] / double(x.size());
    return c;
  };
  std::ofstream out(r.dir + "/outlines.dat");
  out << "# " << r.name << ": mid-plane outlines, x/a from the pair's centre of mass (vertex mean), z/a from the duct "
         "axis; two gnuplot indices per snapshot (2j: leading capsule, 2j + 1: lagging), each segment its own line; type "
      << [&] {
           const auto o = pairOutcome(r);
           return std::string(name(o.c.type)) +
                  (o.c.stability != PairStability::None ? std::string(", ") + name(o.c.stability) : std::string());
         }()
      << "\n";
  std::vector<double> times;
  const int m = std::min<int>(snapshots, int(n));
  for (int j = 0; j < m; ++j) {
    const std::size_t i = m == 1 ? n - 1 : std::size_t(std::lround(double(j) * double(n - 1) / double(m - 1)));
    times.push_back(ml.time[i]);
    const auto c0 = centroid(ml.positions[i]), c1 = centroid(mg.positions[i]);
    const double xm = 0.5 * (c0[0] + c1[0]), ym = 0.5 * (c0[1] + c1[1]);
    out << "# t = " << ml.time[i] << " t_ad\n";
    for (const auto* mesh : {&ml, &mg}) {
      for (const auto& s : planeSection(mesh->positions[i], mesh->faces, 1, ym))
        out << (s.a[0] - xm) / a << " " << (s.a[1] - cz) / a << "\n"
            << (s.b[0] - xm) / a << " " << (s.b[1] - cz) / a << "\n\n";
      out << "\n";  // with the segment's own blank line: a new index
    }
  }
  if (!out) throw std::runtime_error("cannot write " + r.dir + "/outlines.dat");
  return times;
}

void writePairTimeSeries(const run::RunRecord& r, const PairSeries& s, const PairClass& c,
                         const PairCriteria& crit) {
  std::ofstream dat(r.dir + "/pair.dat");
  dat << "# " << r.name << ": t/t_ad, dx/a (x_lead - x_lag, nearest image), z_lead/h, z_lag/h; type " << name(c.type)
      << (c.stability != PairStability::None ? std::string(", ") + name(c.stability) : std::string()) << "\n";
  for (std::size_t j = 0; j < s.t.size(); ++j)
    dat << s.t[j] << " " << nearestImage(s.x_lead_a[j] - s.x_lag_a[j], crit.box_length_a) << " " << s.z_lead_h[j] << " "
        << s.z_lag_h[j] << "\n";
  if (!dat) throw std::runtime_error("cannot write " + r.dir + "/pair.dat");
}

DuctPairSummary summariseDuctPairs(const std::vector<run::RunRecord>& runs) {
  DuctPairSummary out;
  std::vector<DuctPairOutcome> outcomes;
  std::ostringstream o;
  o << "{\"figure\": \"fig07\", \"paper\": \"Owen & Krueger 2022, section 4.2, Table 3, Figs. 6-8\""
    << ", \"positions\": \"x, dx in a (dx = x_lead - x_lag, nearest periodic image); z in h from the mid-plane; t in "
       "t_ad = a / U_max\",\n \"runs\": [";
  std::vector<PairSeries> series;
  std::vector<PairCriteria> crits;
  for (const auto& r : runs) {
    series.push_back(pairSeries(r));
    outcomes.push_back(pairOutcome(r, series.back()));
    crits.push_back(runPairCriteria(r));
  }
  const PairMapStatements st = summarisePairMap(outcomes);
  out.statements = st;

  // The approach law per La at the map resolution, from the runs apart at the
  // map's common bound (analysis/pair_approach.hpp; session 28).
  const ApproachOptions aopt;
  const auto laKey = [](double la) { return std::llround(la * 1e6); };
  std::map<long long, std::vector<ApproachWindow>> windows;  // laKey(La) -> windows
  std::map<long long, int> law_runs;
  std::vector<std::vector<double>> dx_abs(runs.size());
  std::vector<bool> apart(runs.size(), false);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PairCriteria& crit = crits[i];
    for (std::size_t j = 0; j < series[i].t.size(); ++j)
      dx_abs[i].push_back(std::fabs(nearestImage(series[i].x_lead_a[j] - series[i].x_lag_a[j], crit.box_length_a)));
    const auto& p = outcomes[i];
    const double range_a = crit.interaction_range_h * crit.h_over_a;
    if (!sameA(p.a, st.mapA(p.la)) || p.failed || p.c.t_scatter >= 0 ||
        !apartAtBound(series[i].t, dx_abs[i], range_a, crit.settle_window, aopt))
      continue;
    apart[i] = true;
    const auto w = approachWindows(series[i].t, dx_abs[i], range_a, aopt);
    auto& all = windows[laKey(p.la)];
    all.insert(all.end(), w.begin(), w.end());
    ++law_runs[laKey(p.la)];
  }
  std::map<long long, ApproachLaw> laws;
  for (const auto& [la, w] : windows) laws[la] = fitApproachLaw(w, aopt.ref_a);

  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const PairSeries& s = series[i];
    const auto& p = outcomes[i];
    const auto& c = p.c;
    const PairCriteria& crit = crits[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(r.name) << ", \"La\": " << jsonNumber(p.la)
      << ", \"dx0_a\": " << jsonNumber(p.dx0_a) << ", \"z0_lead_h\": " << jsonNumber(p.z0_lead_h)
      << ", \"z0_lag_h\": " << jsonNumber(p.z0_lag_h) << ", " << run::provenanceJson(r)
      << ", \"status\": " << jsonString(r.status) << ", \"failure\": " << jsonString(r.failure)
      << ", \"stop_reason\": " << jsonString(r.stop_reason) << ", \"t_end\": " << jsonNumber(s.t.back())
      << ",\n   \"type\": " << jsonString(name(c.type)) << ", \"stability\": " << stabilityJson(c.stability)
      << ", \"decided\": " << jsonBool(c.decided) << ", \"t_decided\": " << (c.decided ? jsonNumber(c.t_decided) : "null")
      << ", \"reason\": " << jsonString(c.reason) << ", \"t_pass\": " << (c.t_pass >= 0 ? jsonNumber(c.t_pass) : "null")
      << ", \"t_swap\": " << (c.t_swap >= 0 ? jsonNumber(c.t_swap) : "null")
      << ", \"t_scatter\": " << (c.t_scatter >= 0 ? jsonNumber(c.t_scatter) : "null")
      << ", \"dx_end_a\": " << jsonNumber(c.dx_end_a) << ", \"dx_range_a\": [" << jsonNumber(c.dx_min_a) << ", "
      << jsonNumber(c.dx_max_a) << "], \"approached\": " << jsonBool(c.approached)
      << ", \"frozen_apart\": " << jsonBool(c.frozen_apart) << ", \"closing_in\": " << jsonBool(c.closing_in);
    if (c.stability == PairStability::Stable)
      o << ", \"t_settled\": " << jsonNumber(c.t_settled) << ", \"dx_eq_a\": " << jsonNumber(c.dx_eq_a)
        << ", \"z_lead_eq_h\": " << jsonNumber(c.z_lead_eq_h) << ", \"z_lag_eq_h\": " << jsonNumber(c.z_lag_eq_h)
        << ", \"converging\": " << jsonBool(c.converging);
    if (c.converging && c.converge_gamma > 0)
      o << ", \"converge_gamma_per_tad\": " << jsonNumber(c.converge_gamma)
        << ", \"converge_gamma_err\": " << jsonNumber(c.converge_gamma_err)
        << ", \"converge_span_tad\": " << jsonNumber(c.converge_span);
    o << ", \"tail_dx_a\": {\"mean\": " << jsonNumber(c.tail_dx_mean_a) << ", \"min\": " << jsonNumber(c.tail_dx_min_a)
      << ", \"max\": " << jsonNumber(c.tail_dx_max_a) << ", \"slope_per_tad\": " << jsonNumber(c.tail_dx_slope) << "}";
    if (c.tail_z_range_h > 0) o << ", \"tail_z_range_h\": " << jsonNumber(c.tail_z_range_h);
    o << ", \"criteria\": {\"scatter_distance_a\": " << jsonNumber(crit.scatter_distance_a)
      << ", \"swap_margin_h\": " << jsonNumber(crit.swap_margin_h) << ", \"pass_margin_a\": " << jsonNumber(crit.pass_margin_a)
      << ", \"settle_window_tad\": " << jsonNumber(crit.settle_window)
      << ", \"settle_speed_a_per_tad\": " << jsonNumber(crit.settle_speed_a)
      << ", \"converge_window_tad\": " << jsonNumber(crit.convergeWindow())
      << ", \"converge_band_a\": " << jsonNumber(crit.converge_band_a)
      << ", \"converge_min_swing_a\": " << jsonNumber(crit.converge_min_swing_a)
      << ", \"partial_lateral_band_h\": " << jsonNumber(crit.partial_lateral_band_h) << "}"
      << ", \"volume_drift_max\": " << jsonNumber(maxVolumeDrift(r)) << invertedJson(r);
    // (a law whose speed does not fall with distance, k <= 0, is no approach law: no prediction)
    if (const auto law = laws.find(laKey(p.la)); apart[i] && law->second.fitted && law->second.k > 0) {
      // where the law puts the pair's crossing of target_a, against where the run (if longer) crossed
      const double d = valueAt(s.t, dx_abs[i], aopt.t_to);
      const double crossed = firstCrossing(s.t, dx_abs[i], aopt.target_a, aopt.t_to);
      o << ", \"approach\": {\"dx_at_bound_a\": " << jsonNumber(d)
        << ", \"t_cross_predicted\": " << jsonNumber(aopt.t_to + approachTime(law->second, d, aopt.target_a))
        << ", \"t_cross\": " << (crossed >= 0 ? jsonNumber(crossed) : "null") << "}";
    }
    o << "}";
    writePairTimeSeries(r, s, c, crit);
  }
  o << "]";

  o << ",\n \"map_a\": " << jsonNumber(st.map_a) << ", \"map_a_by_La\": {";
  for (auto it = st.map_a_by_la.begin(); it != st.map_a_by_la.end(); ++it)
    o << (it == st.map_a_by_la.begin() ? "" : ", ") << jsonString(jsonNumber(double(it->first) * 1e-6)) << ": "
      << jsonNumber(it->second);
  o << "}, \"undecided\": " << st.undecided << ",\n \"approach_law\": {\"rule\": "
    << jsonString("v = v_ref exp(-k (|dx|/a - ref_a)) a per t_ad, fitted in ln v over windows of " + jsonNumber(aopt.window) +
                  " t_ad between " + jsonNumber(aopt.t_from) + " and " + jsonNumber(aopt.t_to) +
                  " t_ad where |dx| falls beyond the interaction range, from the runs at the map resolution (not failed, "
                  "not scattered to the scatter distance) apart over the last settle window before " + jsonNumber(aopt.t_to) +
                  " t_ad or their end; per run, approach.dx_at_bound_a is |dx| there and t_cross_predicted when the law "
                  "brings it to " + jsonNumber(aopt.target_a) + "a, t_cross when the run did")
    << ", \"per_La\": [";
  for (auto it = laws.begin(); it != laws.end(); ++it) {
    const auto& l = it->second;
    o << (it == laws.begin() ? "" : ", ") << "{\"La\": " << jsonNumber(double(it->first) * 1e-6)
      << ", \"runs\": " << law_runs[it->first] << ", \"windows\": " << l.windows << ", \"fitted\": " << jsonBool(l.fitted);
    if (l.fitted)
      o << ", \"v_ref_a_per_tad\": " << jsonNumber(l.v_ref) << ", \"k_per_a\": " << jsonNumber(l.k)
        << ", \"ref_a\": " << jsonNumber(l.ref_a) << ", \"rms_ln\": " << jsonNumber(l.rms_ln);
    o << "}";
  }
  o << "]},\n \"panels\": [";
  for (std::size_t i = 0; i < st.cells.size(); ++i) {
    const auto& c = st.cells[i];
    o << (i ? ",\n  " : "\n  ") << "{\"a\": " << jsonNumber(c.a) << ", \"La\": " << jsonNumber(c.la)
      << ", \"dx0_a\": " << jsonNumber(c.dx0_a) << ", \"runs\": " << c.runs << ", \"decided\": " << c.decided
      << ", \"captures\": " << c.captures << ", \"capture_fraction\": " << jsonNumber(c.capture_fraction)
      << ", \"stable\": " << c.stable << ", \"partially_stable\": " << c.partially_stable << ", \"failed\": " << c.failed
      << ", \"by_type\": {";
    for (int t = 0; t < kPairTypes; ++t)
      o << (t ? ", " : "") << jsonString(name(PairType(t))) << ": " << c.by_type[std::size_t(t)];
    o << "}}";
  }
  o << "],\n \"per_La\": [";
  for (std::size_t i = 0; i < st.la.size(); ++i) {
    const auto& l = st.la[i];
    o << (i ? ",\n  " : "\n  ") << "{\"La\": " << jsonNumber(l.la) << ", \"runs\": " << l.runs << ", \"captures\": "
      << l.captures << ", \"swap_capture\": " << l.swap_capture << ", \"pass_capture\": " << l.pass_capture
      << ", \"partially_stable\": " << l.partially_stable << ", \"captures_opposite_sides\": " << l.captures_opposite_sides
      << ", \"opposite_side_fraction\": " << jsonNumber(l.opposite_side_fraction) << ", \"mirror_pairs\": " << l.mirror_pairs
      << ", \"mirror_alike\": " << l.mirror_alike << ", \"mirror_symmetry\": " << jsonNumber(l.mirror_symmetry) << "}";
  }
  o << "],\n \"lines\": [";
  for (std::size_t i = 0; i < st.lines.size(); ++i) {
    const auto& l = st.lines[i];
    o << (i ? ",\n  " : "\n  ") << "{\"a\": " << jsonNumber(l.a) << ", \"La\": " << jsonNumber(l.la)
      << ", \"dx0_a\": " << jsonNumber(l.dx0_a) << ", \"z0_lead_h\": " << jsonNumber(l.z0_lead_h)
      << ", \"runs\": " << l.runs << ", \"stable\": " << l.stable << ", \"stable_dx_a\": [" << jsonNumber(l.stable_dx_min_a) << ", "
      << jsonNumber(l.stable_dx_max_a) << "], \"partially_stable\": " << l.partially_stable << ", \"partial_dx_a\": ["
      << jsonNumber(l.partial_dx_min_a) << ", " << jsonNumber(l.partial_dx_max_a) << "]}";
  }
  o << "],\n \"convergence\": [";
  for (std::size_t i = 0; i < st.convergence.size(); ++i) {
    const auto& c = st.convergence[i];
    o << (i ? ",\n  " : "\n  ") << "{\"La\": " << jsonNumber(c.la) << ", \"dx0_a\": " << jsonNumber(c.dx0_a)
      << ", \"z0_lead_h\": " << jsonNumber(c.z0_lead_h) << ", \"z0_lag_h\": " << jsonNumber(c.z0_lag_h)
      << ", \"settle_speed_a_per_tad\": " << jsonNumber(c.settle_speed_a) << ", \"settle_window_tad\": " << jsonNumber(c.settle_window)
      << ", \"runs\": [";
    for (std::size_t j = 0; j < c.a.size(); ++j)
      o << (j ? ", " : "") << "{\"a\": " << jsonNumber(c.a[j]) << ", \"mach\": " << jsonNumber(c.mach[j]) << ", \"name\": " << jsonString(c.names[j])
        << ", \"type\": " << jsonString(name(c.type[j])) << ", \"stability\": " << stabilityJson(c.stability[j]) << "}";
    o << "], \"type_kept\": " << jsonBool(c.type_kept) << ", \"stability_kept\": " << jsonBool(c.stability_kept)
      << ", \"has_finer\": " << jsonBool(c.has_finer) << ", \"judged\": " << jsonBool(c.judged)
      << ", \"type_kept_from_map\": " << jsonBool(c.type_kept_from_map) << "}";
  }
  o << "], \"convergence_kept_type\": " << st.kept_type << ", \"convergence_kept_stability\": " << st.kept_stability
    << ", \"convergence_with_finer\": " << st.with_finer << ", \"convergence_kept_type_from_map\": " << st.kept_type_from_map
    << ", \"convergence_undecided_finer\": " << st.undecided_finer;

  // The paper's statements (§4.2), each with our number at the map resolution.
  auto cell = [&](double la, double dx0) -> const PairMapCell* {
    for (const auto& c : st.cells)
      if (sameA(c.a, st.mapA(la)) && c.la == la && c.dx0_a == dx0) return &c;
    return nullptr;
  };
  auto line = [&](double la, double dx0, double zl) -> const PairMapLine* {
    for (const auto& l : st.lines)
      if (sameA(l.a, st.mapA(la)) && l.la == la && l.dx0_a == dx0 && std::fabs(l.z0_lead_h - zl) < 1e-6) return &l;
    return nullptr;
  };
  auto per_la = [&](double la) -> const PairMapLa* {
    for (const auto& l : st.la)
      if (l.la == la) return &l;
    return nullptr;
  };
  std::vector<std::string> claims;
  const auto text = [](const std::string& t) { return jsonString(t); };
  // Judged only over decided runs: a panel of failed runs says nothing of the share.
  if (const auto* c = cell(1, 3); c && c->decided > 0)
    claims.push_back(claim("La = 1, dx0 = 3a: share of starts that capture", "about 0.9",
                           jsonNumber(c->capture_fraction), std::fabs(c->capture_fraction - 0.9) <= 0.1,
                           "within 0.1 of 0.9 (6 of the panel's 61 starts), over its " + std::to_string(c->decided) +
                               " decided runs"));
  else
    claims.push_back(claim("La = 1, dx0 = 3a: share of starts that capture", "about 0.9", text("no decided La = 1, dx0 = 3a run yet"),
                           false, "within 0.1 of 0.9", false));
  // A capture trend: yes/no, then each compared group's fractions over its common starts.
  const auto trend = [&](bool holds, const std::vector<PairMapStatements::Compared>& groups, const std::string& group,
                         const std::string& unit, const std::string& label) {
    std::string ours = holds ? "yes" : "no";
    for (const auto& c : groups)
      ours += "; " + group + " = " + jsonNumber(c.group) + unit + ": " + listed(label, c.values) + " (" +
              std::to_string(c.starts) + " common starts)";
    return text(ours);
  };
  claims.push_back(claim("capture grows more likely as La falls (each dx0)", "yes",
                         trend(st.capture_falls_with_la, st.la_trend, "dx0", "a", "La"), st.capture_falls_with_la,
                         "capture fraction non-increasing in La in every dx0, over the starts decided at every La",
                         st.la_trend_starts > 0));
  claims.push_back(claim("capture grows more likely as dx0 falls (each La)", "yes",
                         trend(st.capture_falls_with_dx0, st.dx0_trend, "La", "", "dx0/a"), st.capture_falls_with_dx0,
                         "capture fraction non-increasing in dx0 at every La, over the starts decided at every dx0",
                         st.dx0_trend_starts > 0));
  {
    std::vector<std::pair<double, double>> v;
    for (const auto& [la, n] : st.new_types_common) v.emplace_back(la, n);
    claims.push_back(claim("swap & capture and pass & capture become rarer as La grows", "yes",
                           text(std::string(st.new_types_fall_with_la ? "yes" : "no") + ": " + listed("La", v) + " (over " +
                                std::to_string(st.new_types_starts) + " starts decided at every La)"),
                           st.new_types_fall_with_la, "their count non-increasing in La", st.new_types_starts > 0));
  }
  {
    std::vector<std::pair<double, double>> v;
    for (const auto& l : st.la) v.emplace_back(l.la, l.partially_stable);
    claims.push_back(claim("partially stable pairs only for La < 100", "yes",
                           text(std::string(st.partially_stable_only_below_100 ? "yes" : "no") +
                                ": partially stable pairs " + listed("La", v)),
                           st.partially_stable_only_below_100, "none at La >= 100 and some below",
                           st.la.size() >= 2));
  }
  if (const auto* l = per_la(100))
    claims.push_back(claim("La = 100: capture mostly with the capsules on different sides", "mostly",
                           jsonNumber(l->opposite_side_fraction), l->opposite_side_fraction > 0.5,
                           "share of captures started with z0_lead z0_lag < 0 above 0.5 (" +
                               std::to_string(l->captures_opposite_sides) + " of " + std::to_string(l->captures) + ")",
                           l->captures > 0));
  else
    claims.push_back(claim("La = 100: capture mostly with the capsules on different sides", "mostly",
                           text("no La = 100 run yet"), false, "share of captures started with z0_lead z0_lag < 0 above 0.5",
                           false));
  claims.push_back(claim("the map is more symmetric in z0_lag for softer capsules", "yes",
                         text(std::string(st.symmetry_grows_as_la_falls ? "yes" : "no") + ": " +
                              listed("La", st.symmetry_common) + " (" + std::to_string(st.symmetry_mirror_pairs) +
                              " mirror pairs decided at every La)"),
                         st.symmetry_grows_as_la_falls,
                         "share of mirror starts (z0_lag, -z0_lag) with the same capture/scatter outcome non-increasing in La",
                         st.symmetry_mirror_pairs > 0));
  // Fig. 8's two lines: judged on the runs the line has (its count in the text).
  if (const auto* l = line(10, 3, 0.2); l && l->partially_stable)
    claims.push_back(claim("La = 10, dx0 = 3a, z0_lead = 0.2h: partially stable axial distances", "about 2.5a to 3.5a",
                           "[" + jsonNumber(l->partial_dx_min_a) + ", " + jsonNumber(l->partial_dx_max_a) + "]",
                           std::fabs(l->partial_dx_min_a - 2.5) <= 0.3 && std::fabs(l->partial_dx_max_a - 3.5) <= 0.3,
                           "each end within 0.3a, over the line's " + std::to_string(l->runs) + " runs"));
  else if (l)
    claims.push_back(claim("La = 10, dx0 = 3a, z0_lead = 0.2h: partially stable axial distances", "about 2.5a to 3.5a",
                           text("none partially stable of the line's " + std::to_string(l->runs) + " runs (" +
                                std::to_string(l->stable) + " stable" +
                                (l->stable ? ", at " + jsonNumber(l->stable_dx_min_a) + "a to " +
                                                 jsonNumber(l->stable_dx_max_a) + "a"
                                           : std::string()) +
                                ")"),
                           false, "each end within 0.3a"));
  else
    claims.push_back(claim("La = 10, dx0 = 3a, z0_lead = 0.2h: partially stable axial distances", "about 2.5a to 3.5a",
                           text("the line has no run yet"), false, "each end within 0.3a", false));
  if (const auto* l = line(100, 3, 0.2); l && l->stable)
    claims.push_back(claim("La = 100, dx0 = 3a, z0_lead = 0.2h: captures end at one axial distance", "one distance",
                           "[" + jsonNumber(l->stable_dx_min_a) + ", " + jsonNumber(l->stable_dx_max_a) + "]",
                           l->stable_dx_max_a - l->stable_dx_min_a <= 0.1,
                           "stable dx_eq within 0.1a of each other, over the line's " + std::to_string(l->runs) +
                               " runs (" + std::to_string(l->stable) + " stable)"));
  else
    claims.push_back(claim("La = 100, dx0 = 3a, z0_lead = 0.2h: captures end at one axial distance", "one distance",
                           text(l ? "no stable capture on the line's " + std::to_string(l->runs) + " runs"
                                  : "the line has no run yet"),
                           false, "stable dx_eq within 0.1a of each other", l != nullptr));
  o << ",\n \"paper_statements\": [";
  for (std::size_t i = 0; i < claims.size(); ++i) o << (i ? ",\n  " : "\n  ") << claims[i];
  o << "],\n \"runs_total\": " << runs.size() << "}\n";
  out.json = o.str();

  // map.dat: one block per (La, dx0) at the map resolution, in ascending order.
  std::ostringstream m;
  int block = 0;
  for (const auto& c : st.cells) {
    if (!sameA(c.a, st.mapA(c.la))) continue;
    m << "# block " << block++ << ": La = " << c.la << ", dx0 = " << c.dx0_a
      << "a; columns z0_lag/h, z0_lead/h, type (0 undecided, 1 swap & scatter, 2 pass & scatter, 3 capture, 4 scatter, "
         "5 swap & capture, 6 pass & capture), stability (0 scattered or undecided, 1 stable, 2 partially stable), name\n";
    for (const auto& p : outcomes)
      if (p.a == c.a && p.la == c.la && p.dx0_a == c.dx0_a)
        m << p.z0_lag_h << " " << p.z0_lead_h << " " << index(p.c.type) << " " << int(p.c.stability) << " " << p.name
          << "\n";
    m << "\n\n";
  }
  out.map_table = m.str();
  return out;
}

}  // namespace softpair::analysis
