#include "analysis/critical_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/json.hpp"

namespace softpair::analysis {

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

namespace {

struct Row {
  const run::RunRecord* r;
  bool pair;
  double la, z0_h;  // z0: the single capsule's, or half the pair's lateral distance
  GrowthRate g;
  bool oscillates = false;  // through the centre and back: no exponential in |z|
  bool spiral = false;      // so the rate is the spiral fit's (spiralGrowthRate), not |z|'s
  double omega = 0;         // the spiral's angular frequency (per t_ad)
  GrowthRate envelope;      // the check: the rate of the extrema's envelope, where there are 3 of them
  std::string envelope_note;  // why there is no envelope rate
  std::string note;  // why it has no rate (failed, no fit)
};

struct Zero {
  RateZero z;
  bool ok = false;
  std::string why;
};

Zero zeroOf(const std::vector<Row>& rows, bool pair, int per_side) {
  std::vector<double> la, rate, err;
  for (const auto& row : rows)
    if (row.pair == pair && row.note.empty()) la.push_back(row.la), rate.push_back(row.g.rate), err.push_back(row.g.rate_err);
  Zero out;
  try {
    out.z = rateZero(la, rate, err, per_side);
    out.ok = true;
  } catch (const std::exception& e) {
    out.why = e.what();
    int runs = 0, oscillating = 0;
    for (const auto& row : rows)
      if (row.pair == pair) ++runs, oscillating += row.oscillates && !row.note.empty();  // too short for the spiral fit
    if (runs == 0) out.why = "no runs of this kind yet";
    else if (oscillating > 0)
      out.why = std::to_string(oscillating) + " of " + std::to_string(runs) +
                " runs oscillate through the centre with too little of a swing in the linear regime for the spiral's rate";
  }
  return out;
}

std::string zeroJson(const Zero& z) {
  if (!z.ok) return "{\"note\": " + jsonString(z.why) + "}";
  return "{\"value\": " + jsonNumber(z.z.value) + ", \"err\": " + jsonNumber(z.z.err) + ", \"bracketed\": " +
         jsonBool(z.z.bracketed) + ", \"bracket\": [" + jsonNumber(z.z.below) + ", " + jsonNumber(z.z.above) +
         "], \"points\": " + std::to_string(z.z.points) + "}";
}

std::string statementJson(const std::string& claim, double paper, const Zero& z, double within) {
  std::ostringstream o;
  o << "{\"claim\": " << jsonString(claim) << ", \"paper\": " << jsonString("about " + jsonNumber(paper));
  if (z.ok && z.z.bracketed) {
    char b[200];
    std::snprintf(b, sizeof b, "%.2f ± %.2f (the growth rate's zero between La = %g and %g)", z.z.value, z.z.err, z.z.below,
                  z.z.above);
    o << ", \"ours\": " << jsonString(b) << ", \"agrees\": " << jsonBool(std::fabs(z.z.value - paper) <= within)
      << ", \"evaluated\": true";
  } else {
    o << ", \"ours\": " << jsonString("not evaluated: " + (z.ok ? std::string("no sign change of the rate among the runs") : z.why))
      << ", \"agrees\": false, \"evaluated\": false";
  }
  o << ", \"rule\": " << jsonString("|La_cr - " + jsonNumber(paper) + "| <= " + jsonNumber(within)) << "}";
  return o.str();
}

}  // namespace

CriticalLaSummary summariseCriticalLa(const std::vector<run::RunRecord>& runs, const CriticalLaOptions& opt) {
  std::vector<Row> rows;
  for (const auto& r : runs) {
    const std::size_t nc = r.scene.capsules.size();
    if (nc != 1 && nc != 2)
      throw std::invalid_argument("critical-la: run " + r.dir + " has " + std::to_string(nc) + " capsules, needs one or two");
    const bool pair = nc == 2;
    const double h = 0.5 * r.scene.box[2];  // lengths in a; the duct's half height
    const auto& t = run::seriesColumn(r, 0, "time");
    const auto& z0 = run::seriesColumn(r, 0, "z");
    // A pair on opposite sides: its antisymmetric lateral mode, half the distance.
    std::vector<double> z(z0.size());
    if (pair) {
      const auto& z1 = run::seriesColumn(r, 1, "z");
      if (z1.size() != z0.size()) throw std::runtime_error("critical-la: run " + r.dir + ": the capsules' series differ in length");
      for (std::size_t i = 0; i < z.size(); ++i) z[i] = 0.5 * (z0[i] - z1[i]) / h;
    } else {
      for (std::size_t i = 0; i < z.size(); ++i) z[i] = z0[i] / h;
    }
    std::ofstream dat(r.dir + "/lateral.dat");
    dat << "# " << r.name << ": t/t_ad, " << (pair ? "(z_lead - z_lag)/(2h) (pair)" : "z/h (single capsule)") << "\n";
    for (std::size_t i = 0; i < t.size(); ++i) dat << t[i] << " " << z[i] << "\n";
    if (!dat) throw std::runtime_error("cannot write " + r.dir + "/lateral.dat");
    const auto& c = r.scene.capsules;
    Row row{&r, pair, c[0].softness, (pair ? 0.5 * (c[0].position[2] - c[1].position[2]) : c[0].position[2]) / h};
    if (pair && c[1].softness != c[0].softness)
      throw std::invalid_argument("critical-la: run " + r.dir + ": the pair's capsules differ in La");
    if (!r.failure.empty()) {
      row.note = "failed: " + r.failure;
    } else {
      try {
        row.g = lateralGrowthRate(t, z, pair ? opt.t_from_pair : opt.t_from, opt.z_max_h, opt.z_min_h, opt.min_span);
      } catch (const std::exception& e) {
        row.note = e.what();
        // Through the centre and back: a spiral. Its rate from the fit of the
        // whole oscillation (which needs half a period, not three extrema: a
        // growing spiral leaves the linear regime after about one swing); the
        // envelope of the extrema, where there are enough, as the check.
        row.oscillates = row.note.find("crosses the centre") != std::string::npos;
        if (row.oscillates) {
          const double from = pair ? opt.t_from_pair : opt.t_from;
          try {
            row.g = spiralGrowthRate(t, z, from, opt.z_max_h, &row.omega);
            row.spiral = true;
            row.note.clear();
          } catch (const std::exception& e2) {
            row.note += "; " + std::string(e2.what());
          }
          try {
            row.envelope = envelopeGrowthRate(t, z, from, opt.z_min_h);
          } catch (const std::exception& e3) {
            row.envelope_note = e3.what();
          }
        }
      }
    }
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.pair != b.pair ? b.pair : a.la < b.la; });
  CriticalLaSummary s;
  for (const auto& row : rows) {
    if (row.note.empty()) ++s.fitted;
    else s.failed += row.note.rfind("failed", 0) == 0;
  }
  const Zero single = zeroOf(rows, false, opt.per_side), pair = zeroOf(rows, true, opt.per_side);
  s.zero = single.z, s.have_zero = single.ok;
  s.zero_pair = pair.z, s.have_zero_pair = pair.ok;
  std::ostringstream o, tab;
  for (int kind = 0; kind < 2; ++kind) {
    tab << "# critical La, " << (kind ? "pairs" : "single capsules")
        << ": La, growth rate (1/t_ad), its standard error (one line per fitted run)\n";
    for (const auto& row : rows)
      if (row.pair == bool(kind) && row.note.empty()) tab << row.la << " " << row.g.rate << " " << row.g.rate_err << "\n";
    tab << "\n\n";
  }
  for (int kind = 0; kind < 2; ++kind) {
    const Zero& z = kind ? pair : single;
    tab << "# the zero of the rate, " << (kind ? "pairs" : "single capsules") << ": La_cr, its standard error, bracket below, above\n";
    if (z.ok) tab << z.z.value << " " << z.z.err << " " << z.z.below << " " << z.z.above << "\n";
    tab << "\n\n";
  }
  o << "{\"what\": \"critical La: lateral growth rate near the centreline, of z (single capsule) or (z_lead - z_lag)/2 (pair)\",\n"
    << " \"options\": {\"t_from_t_ad\": " << jsonNumber(opt.t_from) << ", \"t_from_pair_t_ad\": " << jsonNumber(opt.t_from_pair)
    << ", \"z_max_h\": " << jsonNumber(opt.z_max_h) << ", \"z_min_h\": " << jsonNumber(opt.z_min_h) << ", \"min_span_t_ad\": " << jsonNumber(opt.min_span) << ", \"per_side\": " << opt.per_side << "},\n \"runs\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(row.r->name) << ", \"kind\": " << jsonString(row.pair ? "pair" : "single")
      << ", \"La\": " << jsonNumber(row.la) << ", \"z0_h\": " << jsonNumber(row.z0_h) << ", \"status\": " << jsonString(row.r->status);
    if (row.note.empty())
      o << ", \"rate_per_t_ad\": " << jsonNumber(row.g.rate) << ", \"rate_err\": " << jsonNumber(row.g.rate_err)
        << ", \"fit_t_ad\": [" << jsonNumber(row.g.t_from) << ", " << jsonNumber(row.g.t_to) << "], \"points\": " << row.g.points
        << ", \"centre\": " << jsonString(row.g.rate < 0 ? "stable" : "unstable")
        << ", \"fit\": " << jsonString(row.spiral ? "spiral exp(rate t) (a cos wt + b sin wt) (oscillates through the centre)" : "log|z|");
    if (row.note.empty() && row.spiral) {
      o << ", \"omega_per_t_ad\": " << jsonNumber(row.omega) << ", \"envelope_check\": ";
      if (row.envelope_note.empty())
        o << "{\"rate_per_t_ad\": " << jsonNumber(row.envelope.rate) << ", \"rate_err\": " << jsonNumber(row.envelope.rate_err)
          << ", \"extrema\": " << row.envelope.points << "}";
      else
        o << "{\"note\": " << jsonString(row.envelope_note) << "}";
    }
    else
      o << ", \"note\": " << jsonString(row.note);
    o << ", " << run::provenanceJson(*row.r) << "}";
  }
  o << "],\n \"critical_La\": " << zeroJson(single) << ",\n \"critical_La_pair\": " << zeroJson(pair)
    << ",\n \"paper_statements\": [\n  "
    << statementJson("single-capsule critical La (centreline below, off-centre above), from growth rates", opt.paper_la_cr, single,
                     opt.agree_within);
  // The pairs' statement even without pair runs (then "not evaluated"), so
  // that a report built while they run keeps the claim in its table.
  o << ",\n  " << statementJson("pair critical La at chi = 0.4, from growth rates", opt.paper_la_cr_pair, pair, opt.agree_within);
  o << "]}\n";
  s.json = o.str();
  s.table = tab.str();
  return s;
}

}  // namespace softpair::analysis
