#include "analysis/duct_migration_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/json.hpp"
#include "lattice/fluid.hpp"

namespace softpair::analysis {

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

namespace {

const std::vector<double>& column(const run::RunRecord& r, const std::string& name) {
  if (r.capsules.empty()) throw std::runtime_error(r.dir + ": no capsule series");
  const auto it = r.capsules[0].find(name);
  if (it == r.capsules[0].end()) throw std::runtime_error(r.dir + ": capsule series lacks column " + name);
  return it->second;
}

// w / a: the duct's half-width in capsule radii (scene box edges are in a).
double wOverA(const run::RunRecord& r) { return 0.5 * r.scene.box[1]; }

double maxVolumeDrift(const run::RunRecord& r) {
  double m = 0;
  for (double v : column(r, "volume_rel")) m = std::max(m, std::fabs(v - 1));
  return m;
}

// Mean lateral speed (w per t_ad) over the last `window` of the series.
double finalSpeed(const CrossSectionTrajectory& t, double window) {
  const std::size_t n = t.t.size();
  if (n < 2) return NAN;
  std::size_t i = n - 1;
  while (i > 0 && t.t.back() - t.t[i - 1] <= window) --i;
  if (i == n - 1) i = n - 2;
  return std::hypot(t.y.back() - t.y[i], t.z.back() - t.z[i]) / (t.t.back() - t.t[i]);
}

// The shared provenance plus how the run ended.
std::string provenance(const run::RunRecord& r) {
  std::ostringstream o;
  o << run::provenanceJson(r) << ", \"status\": " << jsonString(r.status)
    << ", \"failure\": " << jsonString(r.failure) << ", \"stop_reason\": " << jsonString(r.stop_reason)
    << ", \"stopped_at_time\": " << (r.stopped_at_time >= 0 ? jsonNumber(r.stopped_at_time) : "null");
  return o.str();
}

}  // namespace

CrossSectionTrajectory crossSectionTrajectory(const run::RunRecord& r) {
  if (r.scene.kind != scene::Kind::Duct) throw std::runtime_error(r.dir + ": not a duct run");
  if (r.capsules.size() != 1) throw std::runtime_error(r.dir + ": a migration run has exactly one capsule");
  const double w = wOverA(r);
  CrossSectionTrajectory t;
  const auto& time = column(r, "time");
  const auto& y = column(r, "y");
  const auto& z = column(r, "z");
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!t.t.empty() && time[i] <= t.t.back()) continue;  // a resumed run may repeat its last output
    t.t.push_back(time[i]);
    t.y.push_back(y[i] / w);
    t.z.push_back(z[i] / w);
  }
  return t;
}

EquilibriumCriterion runCriterion(const run::RunRecord& r) {
  EquilibriumCriterion c;
  c.window = r.scene.stop_window;
  c.max_speed = r.scene.stop_speed / wOverA(r);  // a per t_ad -> w per t_ad
  return c;
}

DuctMigrationSummary summariseDuctMigration(const std::vector<run::RunRecord>& runs, const DuctMigrationOptions& opt) {
  DuctMigrationSummary out;
  struct Row {
    std::string name, precision;
    double re, la, start_y, start_z, a, wall;
    bool reached;
    double y, z, r;
    std::string type;
    RadialApproach radial;  // fitted only for a start on a diagonal or a face axis
  };
  std::vector<Row> rows;
  std::vector<CrossSectionTrajectory> tracks;
  std::ostringstream o;
  o << "{\"figure\": \"fig04\", \"paper\": \"Owen & Krueger 2022, section 3.2, Table 2, Fig. 4\""
    << ", \"positions\": \"centroid / w from the duct axis; time t / t_ad, t_ad = a / U_max\""
    << ", \"line_tolerance_w\": " << jsonNumber(opt.line_tol) << ",\n \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    tracks.push_back(crossSectionTrajectory(r));
    const CrossSectionTrajectory& t = tracks.back();
    const EquilibriumCriterion c = runCriterion(r);
    Equilibrium e;
    if (t.t.size() >= 3) e = findEquilibrium(t, c, opt.line_tol);
    const bool on_line = e.reached && e.type != EquilibriumType::Other;
    out.reached += e.reached;
    out.on_line += on_line;
    out.failed += !r.failure.empty();
    const auto& cap = r.scene.capsules.at(0);
    RadialApproachOptions rao;
    rao.line_tol = opt.line_tol;
    const RadialApproach ra = t.t.size() >= 3 ? fitRadialApproach(t, rao) : RadialApproach{};
    rows.push_back({r.name, lattice::name(r.scene.fluid.precision), r.scene.reynolds, cap.softness, t.y.front(),
                    t.z.front(), r.scene.a, r.wall_seconds, e.reached, e.y, e.z, e.r, name(e.type), ra});
    double type_off = 0;
    const EquilibriumType end_type = classifyPosition(t.y.back(), t.z.back(), opt.line_tol, &type_off);
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(r.name) << ", \"Re_c\": " << jsonNumber(r.scene.reynolds)
      << ", \"La\": " << jsonNumber(cap.softness) << ", \"kappa_alpha\": " << jsonNumber(cap.kappa_alpha)
      << ", \"kappa_b\": " << jsonNumber(cap.kappa_b) << ", \"start\": [" << jsonNumber(t.y.front()) << ", "
      << jsonNumber(t.z.front()) << "], " << provenance(r) << ",\n   \"t_end\": " << jsonNumber(t.t.back())
      << ", \"end\": [" << jsonNumber(t.y.back()) << ", " << jsonNumber(t.z.back()) << "], \"end_r\": "
      << jsonNumber(std::hypot(t.y.back(), t.z.back())) << ", \"end_type\": " << jsonString(name(end_type))
      << ", \"end_speed_w_per_tad\": " << jsonNumber(finalSpeed(t, c.window))
      << ", \"criterion\": {\"window_tad\": " << jsonNumber(c.window) << ", \"max_speed_w_per_tad\": "
      << jsonNumber(c.max_speed) << "}"
      << ",\n   \"equilibrium\": {\"reached\": " << jsonBool(e.reached);
    if (e.reached)
      o << ", \"t_reached\": " << jsonNumber(e.t_reached) << ", \"y\": " << jsonNumber(e.y) << ", \"z\": "
        << jsonNumber(e.z) << ", \"r\": " << jsonNumber(e.r) << ", \"type\": " << jsonString(name(e.type))
        << ", \"off_line\": " << jsonNumber(e.off_line) << ", \"on_symmetry_line\": " << jsonBool(on_line)
        << ", \"max_speed_seen\": " << jsonNumber(e.max_speed_seen);
    // Where the slow drift leads (a failed run has no end state to judge).
    AngularDriftOptions ao;
    ao.line_tol = opt.line_tol;
    const AngularDrift ad = t.t.size() >= 3 ? fitAngularDrift(t, ao) : AngularDrift{};
    const bool mode_holds = ad.fitted && ad.r2 >= opt.min_r2 &&
                            std::fabs(ad.A_first - ad.A) <= opt.mode_tolerance * std::fabs(ad.A) &&
                            std::fabs(ad.A_second - ad.A) <= opt.mode_tolerance * std::fabs(ad.A);
    const bool towards = r.failure.empty() && ad.heading != EquilibriumType::Other && (!ad.fitted || mode_holds);
    out.towards_line += towards;
    o << "},\n   \"angular_drift\": {\"fitted\": " << jsonBool(ad.fitted) << ", \"reason\": " << jsonString(ad.reason)
      << ", \"heading\": " << jsonString(name(ad.heading)) << ", \"theta_end_deg\": " << jsonNumber(ad.theta_end * 45 / std::atan(1.0));
    if (ad.fitted)
      o << ", \"t_from\": " << jsonNumber(ad.t_from) << ", \"A_per_tad\": " << jsonNumber(ad.A) << ", \"A_err\": "
        << jsonNumber(ad.A_err) << ", \"A_halves\": [" << jsonNumber(ad.A_first) << ", " << jsonNumber(ad.A_second)
        << "], \"r2\": " << jsonNumber(ad.r2) << ", \"mode_holds\": " << jsonBool(mode_holds)
        << ", \"t_to_line_tad\": " << jsonNumber(ad.t_to_line);
    o << ", \"towards_line\": " << jsonBool(towards) << "}";
    if (ra.line != EquilibriumType::Other) {
      // Released on a line: the radial approach fitted (r_eq without waiting).
      o << ",\n   \"radial_approach\": {\"line\": " << jsonString(name(ra.line)) << ", \"fitted\": " << jsonBool(ra.fitted)
        << ", \"decided\": " << jsonBool(ra.decided) << ", \"reason\": " << jsonString(ra.reason);
      if (ra.fitted)
        o << ", \"r_eq\": " << jsonNumber(ra.r_eq) << ", \"r_eq_err\": " << jsonNumber(ra.r_eq_err)
          << ", \"r_eq_shift_late_refit\": " << jsonNumber(ra.r_eq_shift)
          << ", \"B\": " << jsonNumber(ra.B) << ", \"T_tad\": " << jsonNumber(ra.T) << ", \"T_err\": " << jsonNumber(ra.T_err)
          << ", \"rms_w\": " << jsonNumber(ra.rms) << ", \"t_from\": " << jsonNumber(ra.t_from) << ", \"t_to\": "
          << jsonNumber(ra.t_to) << ", \"relaxations\": " << jsonNumber(ra.relaxations) << ", \"points\": " << ra.points;
      o << "}";
    }
    o << ", \"volume_drift_max\": " << jsonNumber(maxVolumeDrift(r)) << "}";
    std::ofstream dat(r.dir + "/trajectory.dat");
    dat << "# " << r.name << ": t/t_ad, y/w, z/w, r/w (capsule centroid from the duct axis)\n";
    for (std::size_t j = 0; j < t.t.size(); ++j)
      dat << t.t[j] << " " << t.y[j] << " " << t.z[j] << " " << std::hypot(t.y[j], t.z[j]) << "\n";
    if (!dat) throw std::runtime_error("cannot write " + r.dir + "/trajectory.dat");
  }
  o << "],\n \"r_eq_against_La\": [";
  // Paper / Schaaf & Stark (2017): at fixed Re_c the equilibrium moves away
  // from the centre as La grows. Checked among runs with the same Re_c, start,
  // resolution and precision that reached one.
  std::map<std::string, std::vector<const Row*>> groups;
  for (const auto& r : rows)
    if (r.reached) {
      std::ostringstream k;
      k << r.re << " " << r.start_y << " " << r.start_z << " " << r.a << " " << r.precision;
      groups[k.str()].push_back(&r);
    }
  bool first = true;
  for (auto& [key, g] : groups) {
    if (g.size() < 2) continue;
    std::sort(g.begin(), g.end(), [](const Row* p, const Row* q) { return p->la < q->la; });
    bool grows = true;
    for (std::size_t j = 1; j < g.size(); ++j) grows = grows && g[j]->r > g[j - 1]->r;
    o << (first ? "\n  " : ",\n  ") << "{\"Re_c\": " << jsonNumber(g[0]->re) << ", \"a\": " << jsonNumber(g[0]->a)
      << ", \"precision\": " << jsonString(g[0]->precision) << ", \"start\": [" << jsonNumber(g[0]->start_y) << ", "
      << jsonNumber(g[0]->start_z) << "], \"La\": [";
    for (std::size_t j = 0; j < g.size(); ++j) o << (j ? ", " : "") << jsonNumber(g[j]->la);
    o << "], \"r_eq\": [";
    for (std::size_t j = 0; j < g.size(); ++j) o << (j ? ", " : "") << jsonNumber(g[j]->r);
    o << "], \"type\": [";
    for (std::size_t j = 0; j < g.size(); ++j) o << (j ? ", " : "") << jsonString(g[j]->type);
    o << "], \"r_eq_grows_with_La\": " << jsonBool(grows) << "}";
    first = false;
  }
  o << "]";
  if (!opt.reference_run.empty()) {
    // Against the reference run (the finest, or the finest stable cell of a
    // map): the distance between the fitted radial equilibria where both were
    // released on the same line and decided one (on one line the distance is
    // |r - r_ref|), else between the equilibria where both reached one, else
    // between the positions at the last time both series cover.
    const auto ref = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.name == opt.reference_run; });
    if (ref == rows.end()) throw std::invalid_argument("duct-migration: reference run " + opt.reference_run + " not given");
    const auto& ref_t = tracks[std::size_t(ref - rows.begin())];
    o << ",\n \"reference_run\": " << jsonString(opt.reference_run) << ", \"errors_vs_reference\": [";
    std::map<std::string, std::map<std::pair<double, std::string>, std::string>> table;  // precision -> (a, name) -> row
    first = true;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      const auto& t = tracks[i];
      double err = NAN, err_r = NAN, when = NAN, sigma = NAN;
      std::string compared = "equilibrium";
      if (r.radial.decided && ref->radial.decided && r.radial.line == ref->radial.line) {
        err_r = r.radial.r_eq - ref->radial.r_eq;
        err = std::fabs(err_r);
        // each r_eq's uncertainty: the fit's standard error and the late
        // refit's shift (the model's), together
        sigma = std::hypot(std::hypot(r.radial.r_eq_err, r.radial.r_eq_shift),
                           std::hypot(ref->radial.r_eq_err, ref->radial.r_eq_shift));
        compared = "fitted radial equilibrium";
      } else if (r.reached && ref->reached) {
        err = std::hypot(r.y - ref->y, r.z - ref->z);
        err_r = r.r - ref->r;
      } else {
        when = std::min(t.t.back(), ref_t.t.back());
        const auto at = [&](const CrossSectionTrajectory& c) {  // last sample at or before `when`
          std::size_t j = std::size_t(std::upper_bound(c.t.begin(), c.t.end(), when + 1e-9) - c.t.begin());
          return j ? j - 1 : 0;
        };
        const std::size_t j = at(t), k = at(ref_t);
        err = std::hypot(t.y[j] - ref_t.y[k], t.z[j] - ref_t.z[k]);
        err_r = std::hypot(t.y[j], t.z[j]) - std::hypot(ref_t.y[k], ref_t.z[k]);
        compared = "position at the last common time";
      }
      o << (first ? "\n  " : ",\n  ") << "{\"name\": " << jsonString(r.name) << ", \"a\": " << jsonNumber(r.a)
        << ", \"precision\": " << jsonString(r.precision) << ", \"wall_seconds\": " << jsonNumber(r.wall)
        << ", \"compared\": " << jsonString(compared) << ", \"at_time\": " << jsonNumber(when)
        << ", \"error_w\": " << jsonNumber(err) << ", \"r_error_w\": " << jsonNumber(err_r)
        << ", \"fit_error_w\": " << jsonNumber(sigma) << "}";
      first = false;
      const auto& rec = runs[i];
      table[r.precision][{r.a, r.name}] =
          jsonNumber(r.a) + " " + jsonNumber(r.wall) + " " + jsonNumber(err) + " " + jsonNumber(std::fabs(err_r)) + " " +
          jsonNumber(rec.derived.mach) + " " + jsonNumber(rec.scene.fluid.tau) + " " +
          (rec.scene.fluid.collision == lattice::CollisionKind::TRT ? "1" : "0") + " " + (rec.failure.empty() ? "1" : "0") +
          " " + jsonNumber(t.t.back()) + " " + (std::isfinite(sigma) ? jsonNumber(sigma) : std::string("NaN")) + " " + r.name + "\n";
    }
    o << "]";
    for (const char* p : {"fp64", "fp32"}) {
      out.table += std::string("# ") + p +
                   ": a, wall s, distance to the reference (equilibrium) / w, |r - r_ref| / w, Ma, tau, "
                   "collision (0 BGK, 1 TRT), stable (1) or stopped by a guard (0), t_end / t_ad, "
                   "uncertainty of the fitted radial equilibria's difference (fit errors and late-refit shifts) / w (NaN: no fit), name\n";
      for (const auto& [key, row] : table[p]) out.table += row;
      out.table += "\n\n";
    }
  }
  o << ",\n \"reached\": " << out.reached << ", \"on_symmetry_line\": " << out.on_line
    << ", \"towards_line\": " << out.towards_line << ", \"mode_criteria\": {\"min_r2\": " << jsonNumber(opt.min_r2)
    << ", \"mode_tolerance\": " << jsonNumber(opt.mode_tolerance) << "}, \"failed\": " << out.failed
    << ", \"runs_total\": " << runs.size() << "}\n";
  out.json = o.str();
  return out;
}

}  // namespace softpair::analysis
