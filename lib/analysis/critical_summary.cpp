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

CriticalLaSummary summariseCriticalLa(const std::vector<run::RunRecord>& runs, const CriticalLaOptions& opt) {
  struct Row {
    const run::RunRecord* r;
    double la, z0_h;
    GrowthRate g;
    std::string note;  // why it has no rate (failed, no fit)
  };
  std::vector<Row> rows;
  for (const auto& r : runs) {
    if (r.scene.capsules.size() != 1)
      throw std::invalid_argument("critical-la: run " + r.dir + " has " + std::to_string(r.scene.capsules.size()) +
                                  " capsules, needs one");
    const double h = 0.5 * r.scene.box[2];  // lengths in a; the duct's half height
    const auto& t = run::seriesColumn(r, 0, "time");
    const auto& za = run::seriesColumn(r, 0, "z");
    std::vector<double> z(za.size());
    for (std::size_t i = 0; i < za.size(); ++i) z[i] = za[i] / h;
    std::ofstream dat(r.dir + "/lateral.dat");
    dat << "# " << r.name << ": t/t_ad, z/h (single capsule)\n";
    for (std::size_t i = 0; i < t.size(); ++i) dat << t[i] << " " << z[i] << "\n";
    if (!dat) throw std::runtime_error("cannot write " + r.dir + "/lateral.dat");
    Row row{&r, r.scene.capsules[0].softness, r.scene.capsules[0].position[2] / h, {}, ""};
    if (!r.failure.empty()) {
      row.note = "failed: " + r.failure;
    } else {
      try {
        row.g = lateralGrowthRate(t, z, opt.t_from, opt.z_max_h);
      } catch (const std::exception& e) {
        row.note = e.what();
      }
    }
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.la < b.la; });
  CriticalLaSummary s;
  std::vector<double> la, rate, err;
  for (const auto& row : rows) {
    if (!row.note.empty()) {
      s.failed += row.note.rfind("failed", 0) == 0;
      continue;
    }
    la.push_back(row.la), rate.push_back(row.g.rate), err.push_back(row.g.rate_err);
  }
  s.fitted = int(la.size());
  bool have_zero = false;
  std::string why;
  try {
    s.zero = rateZero(la, rate, err, opt.per_side);
    have_zero = true;
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::ostringstream o, tab;
  tab << "# critical La: La, growth rate (1/t_ad), its standard error (one line per fitted run)\n";
  for (std::size_t i = 0; i < la.size(); ++i) tab << la[i] << " " << rate[i] << " " << err[i] << "\n";
  tab << "\n\n# the zero of the rate: La_cr, its standard error, bracket below, above\n";
  if (have_zero) tab << s.zero.value << " " << s.zero.err << " " << s.zero.below << " " << s.zero.above << "\n";
  o << "{\"what\": \"critical La of the single capsule: lateral growth rate of |z| released near the centreline\",\n"
    << " \"options\": {\"t_from_t_ad\": " << jsonNumber(opt.t_from) << ", \"z_max_h\": " << jsonNumber(opt.z_max_h)
    << ", \"per_side\": " << opt.per_side << "},\n \"runs\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(row.r->name) << ", \"La\": " << jsonNumber(row.la)
      << ", \"z0_h\": " << jsonNumber(row.z0_h) << ", \"status\": " << jsonString(row.r->status);
    if (row.note.empty())
      o << ", \"rate_per_t_ad\": " << jsonNumber(row.g.rate) << ", \"rate_err\": " << jsonNumber(row.g.rate_err)
        << ", \"fit_t_ad\": [" << jsonNumber(row.g.t_from) << ", " << jsonNumber(row.g.t_to) << "], \"points\": " << row.g.points
        << ", \"centre\": " << jsonString(row.g.rate < 0 ? "stable" : "unstable");
    else
      o << ", \"note\": " << jsonString(row.note);
    o << ", " << run::provenanceJson(*row.r) << "}";
  }
  o << "],\n \"critical_La\": ";
  if (have_zero)
    o << "{\"value\": " << jsonNumber(s.zero.value) << ", \"err\": " << jsonNumber(s.zero.err) << ", \"bracketed\": "
      << jsonBool(s.zero.bracketed) << ", \"bracket\": [" << jsonNumber(s.zero.below) << ", " << jsonNumber(s.zero.above)
      << "], \"points\": " << s.zero.points << "}";
  else
    o << "{\"note\": " << jsonString(why) << "}";
  o << ",\n \"paper_statements\": [\n  {\"claim\": \"single-capsule critical La (centreline below, off-centre above)\", \"paper\": "
    << jsonString("about " + jsonNumber(opt.paper_la_cr));
  const bool evaluated = have_zero && s.zero.bracketed;
  if (evaluated) {
    char b[160];
    std::snprintf(b, sizeof b, "%.2f ± %.2f (the growth rate's zero between La = %g and %g)", s.zero.value, s.zero.err,
                  s.zero.below, s.zero.above);
    o << ", \"ours\": " << jsonString(b) << ", \"agrees\": "
      << jsonBool(std::fabs(s.zero.value - opt.paper_la_cr) <= opt.agree_within) << ", \"evaluated\": true";
  } else {
    o << ", \"ours\": " << jsonString("not evaluated: " + (have_zero ? std::string("no sign change of the rate among the runs") : why))
      << ", \"agrees\": false, \"evaluated\": false";
  }
  o << ", \"rule\": " << jsonString("|La_cr - " + jsonNumber(opt.paper_la_cr) + "| <= " + jsonNumber(opt.agree_within)) << "}]}\n";
  s.json = o.str();
  s.table = tab.str();
  return s;
}

}  // namespace softpair::analysis
