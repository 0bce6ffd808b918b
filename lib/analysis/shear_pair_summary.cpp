#include "analysis/shear_pair_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "analysis/curve.hpp"
#include "io/json.hpp"
#include "lattice/fluid.hpp"

namespace softpair::analysis {

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

namespace {

const std::vector<double>& column(const run::RunRecord& r, std::size_t k, const std::string& name) {
  return run::seriesColumn(r, k, name);
}

// The capsule that starts on the z > 0 side (the digitised curve follows it).
int upperCapsule(const PairTrajectory& t) { return t.z[1].front() > t.z[0].front() ? 1 : 0; }

Curve lateralCurve(const PairTrajectory& t, double scale) {
  const int up = upperCapsule(t);
  Curve c;
  for (std::size_t i = 0; i < t.strain.size(); ++i) {
    if (!c.x.empty() && t.strain[i] <= c.x.back()) continue;
    c.x.push_back(t.strain[i]);
    c.y.push_back(t.z[up][i] * scale);
  }
  return c;
}

std::string lawName(const scene::CapsuleSpec& c) {
  return c.law == membrane::LawKind::NeoHookean ? "neo-hookean" : "skalak";
}

double maxVolumeDrift(const run::RunRecord& r) {
  double m = 0;
  for (std::size_t k = 0; k < r.capsules.size(); ++k)
    for (double v : column(r, k, "volume_rel")) m = std::max(m, std::fabs(v - 1));
  return m;
}

struct Comparison {
  double rms = NAN, rms_normalised = NAN, model_start = NAN, reference_start = NAN;
};

// y_c/(2a) against the digitised curve, as stated and normalised by the initial offset.
Comparison compareWithDigitised(const PairTrajectory& t, const Curve& ref, double strain_max) {
  Comparison c;
  const Curve model = lateralCurve(t, 0.5);
  c.rms = rmsDifference(model, ref, strain_max);
  c.model_start = model.y.front();
  c.reference_start = ref.y.front();
  Curve mn = model, rn = ref;
  for (double& y : mn.y) y /= c.model_start;
  for (double& y : rn.y) y /= c.reference_start;
  c.rms_normalised = rmsDifference(mn, rn, strain_max);
  return c;
}

}  // namespace

PairTrajectory pairTrajectory(const run::RunRecord& r) {
  if (r.capsules.size() != 2) throw std::runtime_error(r.dir + ": a pair run needs exactly two capsules");
  PairTrajectory t;
  t.strain = column(r, 0, "time");
  for (int k = 0; k < 2; ++k) {
    t.x[k] = column(r, k, "x");
    t.z[k] = column(r, k, "z");
  }
  t.box_x = double(r.derived.nodes[0]) / r.scene.a;
  return t;
}

PairOutcome expectedOutcome(double re_p) {
  if (re_p <= 0.375) return PairOutcome::Passing;
  if (re_p >= 0.575) return PairOutcome::Reversing;
  return PairOutcome::Undecided;
}

ShearPairSummary summariseShearPairs(const std::vector<run::RunRecord>& runs, const ShearPairReference& ref) {
  const Curve digitised = ref.csv.empty() ? Curve{} : readCurveCsv(ref.csv);
  ShearPairSummary out;
  out.all_expected = !runs.empty();
  std::ostringstream o;
  o << "{\"figure\": \"fig02\", \"paper\": \"Owen & Krueger 2022, section 3.1, Table 1, Fig. 2\""
    << ", \"expected\": \"passing for Re_p <= 0.375, reversing for Re_p >= 0.575 (paper section 3.1)\""
    << ",\n \"runs\": [";
  struct Key {
    double re;
    std::string law;
    double kappa_b, start_dx, max_abs_z, final_dz;
  };
  std::vector<Key> keys;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const PairTrajectory t = pairTrajectory(r);
    const PairAnalysis p = analysePair(t);
    const PairOutcome expected = expectedOutcome(r.scene.reynolds);
    const bool ok = r.failure.empty() && p.outcome == expected;
    out.all_expected = out.all_expected && ok;
    const auto& c = r.scene.capsules.at(0);
    keys.push_back({r.scene.reynolds, lawName(c), c.kappa_b, t.x[1].front() - t.x[0].front(), p.max_abs_z, p.final_dz});
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(r.name) << ", \"Re_p\": " << jsonNumber(r.scene.reynolds)
      << ", \"law\": " << jsonString(lawName(c)) << ", \"Ca\": " << jsonNumber(c.softness)
      << ", \"kappa_b\": " << jsonNumber(c.kappa_b) << ", \"kappa_alpha\": " << (c.law == membrane::LawKind::Skalak ? jsonNumber(c.kappa_alpha) : "null")
      << ", \"start\": [[" << jsonNumber(t.x[0].front()) << ", " << jsonNumber(t.z[0].front()) << "], ["
      << jsonNumber(t.x[1].front()) << ", " << jsonNumber(t.z[1].front()) << "]], " << run::provenanceJson(r)
      << ",\n   \"outcome\": " << jsonString(name(p.outcome)) << ", \"expected\": " << jsonString(name(expected))
      << ", \"as_expected\": " << jsonBool(ok) << ", \"min_abs_dx\": " << jsonNumber(p.min_abs_dx)
      << ", \"strain_at_min\": " << jsonNumber(p.strain_at_min) << ", \"window_end\": " << jsonNumber(p.window_end)
      << ", \"final_dx\": " << jsonNumber(p.final_dx) << ", \"final_dz\": " << jsonNumber(p.final_dz)
      << ", \"max_abs_z\": " << jsonNumber(p.max_abs_z) << ", \"swapped\": " << jsonBool(p.swapped)
      << ", \"volume_drift_max\": " << jsonNumber(maxVolumeDrift(r)) << ", \"failure\": " << jsonString(r.failure);
    if (!digitised.x.empty() && std::fabs(r.scene.reynolds - 0.75) < 1e-9) {
      const Comparison cmp = compareWithDigitised(t, digitised, ref.strain_max);
      o << ",\n   \"vs_doddi_bagchi\": {\"rms_y_over_2a\": " << jsonNumber(cmp.rms)
        << ", \"rms_normalised_by_start\": " << jsonNumber(cmp.rms_normalised)
        << ", \"start_y_over_2a\": " << jsonNumber(cmp.model_start)
        << ", \"reference_start_y_over_2a\": " << jsonNumber(cmp.reference_start) << "}";
    }
    o << "}";
    std::ofstream dat(r.dir + "/trajectory.dat");
    dat << "# " << r.name << ": gamma_dot t, x0/a, z0/a, x1/a, z1/a, dx/a, dz/a (until |dx| = box/2)\n";
    for (std::size_t j = 0; j < t.strain.size() && t.strain[j] <= p.window_end; ++j)
      dat << t.strain[j] << " " << t.x[0][j] << " " << t.z[0][j] << " " << t.x[1][j] << " " << t.z[1][j] << " "
          << t.x[1][j] - t.x[0][j] << " " << t.z[1][j] - t.z[0][j] << "\n";
    if (!dat) throw std::runtime_error("cannot write " + r.dir + "/trajectory.dat");
    if (r.name == ref.run) {
      std::ofstream lat(r.dir + "/lateral.dat");
      lat << "# gamma_dot t, y_c/(2a) of the capsule starting at z > 0\n";
      const Curve c = lateralCurve(t, 0.5);
      for (std::size_t j = 0; j < c.x.size(); ++j) lat << c.x[j] << " " << c.y[j] << "\n";
    }
  }
  o << "],\n \"skalak_vs_neo_hookean\": [";
  bool first = true;
  for (const auto& s : keys) {
    if (s.law != "skalak") continue;
    for (const auto& n : keys)
      if (n.law == "neo-hookean" && n.re == s.re && n.kappa_b == s.kappa_b && n.start_dx == s.start_dx) {
        o << (first ? "\n  " : ",\n  ") << "{\"Re_p\": " << jsonNumber(s.re) << ", \"kappa_b\": " << jsonNumber(s.kappa_b)
          << ", \"max_abs_z_skalak\": " << jsonNumber(s.max_abs_z) << ", \"max_abs_z_neo_hookean\": "
          << jsonNumber(n.max_abs_z) << ", \"ratio\": " << jsonNumber(s.max_abs_z / n.max_abs_z)
          << ", \"final_abs_dz_ratio\": " << jsonNumber(std::fabs(s.final_dz / n.final_dz)) << "}";
        first = false;
      }
  }
  o << "],\n \"all_as_expected\": " << jsonBool(out.all_expected) << "}\n";
  out.json = o.str();
  return out;
}

SpeedAccuracy summariseSpeedAccuracy(const std::vector<run::RunRecord>& runs, const std::string& reference_run,
                                     const ShearPairReference& digitised) {
  const auto refIt = std::find_if(runs.begin(), runs.end(), [&](const auto& r) { return r.name == reference_run; });
  if (refIt == runs.end()) throw std::invalid_argument("speed-accuracy: reference run " + reference_run + " not given");
  const Curve reference = lateralCurve(pairTrajectory(*refIt), 1.0);
  const Curve dig = digitised.csv.empty() ? Curve{} : readCurveCsv(digitised.csv);
  std::ostringstream o;
  o << "{\"study\": \"speed-accuracy, capsule pair in shear (Fig. 2 scene)\", \"reference_run\": "
    << jsonString(reference_run)
    << ", \"error\": \"RMS over the reference run's samples of z_c/a - z_c,ref/a (capsule starting at z > 0)\""
    << ",\n \"runs\": [";
  std::map<std::string, std::map<double, std::string>> rows;  // precision -> a -> table row
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const PairTrajectory t = pairTrajectory(r);
    const Curve c = lateralCurve(t, 1.0);
    // rmsDifference skips the reference samples outside this run's strain range.
    const double err = rmsDifference(c, reference, c.x.back());
    const double updates = r.derived.latticeNodes() * double(r.steps);
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(r.name) << ", " << run::provenanceJson(r)
      << ", \"node_updates\": " << jsonNumber(updates) << ", \"mlups\": " << jsonNumber(updates / r.wall_seconds / 1e6)
      << ", \"radius_correction\": " << jsonNumber(r.scene.radius_correction)
      << ", \"error_vs_reference_run\": " << jsonNumber(err)
      << ", \"outcome\": " << jsonString(name(analysePair(t).outcome));
    const double err_dig = dig.x.empty() ? NAN : compareWithDigitised(t, dig, digitised.strain_max).rms;
    if (!dig.x.empty()) o << ", \"rms_vs_doddi_bagchi_y_over_2a\": " << jsonNumber(err_dig);
    o << "}";
    // Runs whose meshes are built at a - delta (hydrodynamic_radius_correction)
    // form blocks of their own after the plain ones.
    const std::string block =
        std::string(lattice::name(r.scene.fluid.precision)) + (r.scene.radius_correction > 0 ? " corrected" : "");
    rows[block][r.scene.a] = jsonNumber(r.scene.a) + " " + jsonNumber(r.wall_seconds) +
                                                             " " + jsonNumber(err) + " " + jsonNumber(err_dig) + "\n";
  }
  o << "]}\n";
  SpeedAccuracy out;
  out.json = o.str();
  for (const char* p : {"fp64", "fp32", "fp64 corrected", "fp32 corrected"}) {
    out.table += std::string("# ") + p + ": a, wall seconds, RMS error vs the reference run (z/a), RMS vs digitised (y/(2a))" +
                 (std::string(p).find("corrected") != std::string::npos ? "; meshes at a - delta (hydrodynamic_radius_correction)" : "") + "\n";
    for (const auto& [a, row] : rows[p]) out.table += row;
    out.table += "\n\n";
  }
  return out;
}

}  // namespace softpair::analysis
