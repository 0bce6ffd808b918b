// Square-duct migration summary (lib/analysis/duct_migration_summary.hpp) on
// synthetic run records with known answers: capsules relaxing exponentially
// to chosen equilibria.
#include "analysis/duct_migration_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

using namespace softpair;

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path p = fs::temp_directory_path() / ("softpair_duct_summary_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(p); }
  ~TempDir() { fs::remove_all(p); }
};

// A duct run whose capsule relaxes from (y0, z0) to (ye, ze) (units of w)
// with time constant T (t_ad), sampled every 5 t_ad to t_end.
run::RunRecord relaxingRun(const fs::path& root, const std::string& name, double la, double y0, double z0, double ye,
                           double ze, double T, double t_end, double a = 6) {
  run::RunRecord r;
  r.name = name;
  r.dir = (root / name).string();
  fs::create_directories(r.dir);
  r.status = "finished";
  r.scene.kind = scene::Kind::Duct;
  r.scene.reynolds = 10;
  r.scene.box = {40, 10, 10};  // w = 5a
  r.scene.a = a;
  r.scene.stop_window = 100;
  r.scene.stop_speed = 1e-4;  // a per t_ad: 2e-5 w per t_ad
  scene::CapsuleSpec c;
  c.softness = la;
  r.scene.capsules.push_back(c);
  std::map<std::string, std::vector<double>> s;
  for (double t = 0; t <= t_end + 1e-9; t += 5) {
    const double f = std::exp(-t / T);
    s["time"].push_back(t);
    s["x"].push_back(0);
    s["y"].push_back(5 * (ye + (y0 - ye) * f));  // the series holds positions in a
    s["z"].push_back(5 * (ze + (z0 - ze) * f));
    s["volume_rel"].push_back(1 - 1e-6 * t);
  }
  r.capsules.push_back(s);
  return r;
}

double number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) throw std::runtime_error("no " + key);
  return std::stod(json.substr(at + key.size() + 4));
}

}  // namespace

TEST(DuctMigrationSummary, EquilibriaTypesAndTheLaTrend) {
  TempDir tmp;
  // La 1, 10, 100 settle on the diagonal at r = 0.1, 0.3, 0.5 (T = 100 t_ad):
  // every equilibrium found, on its line, r_eq growing with La.
  std::vector<run::RunRecord> runs;
  const double s2 = std::sqrt(0.5);
  runs.push_back(relaxingRun(tmp.p, "la1", 1, 0.4, 0.2, 0.1 * s2, 0.1 * s2, 100, 2000));
  runs.push_back(relaxingRun(tmp.p, "la10", 10, 0.4, 0.2, 0.3 * s2, 0.3 * s2, 100, 2000));
  runs.push_back(relaxingRun(tmp.p, "la100", 100, 0.4, 0.2, 0.5, 0.0, 100, 2000));  // a face axis
  const auto s = analysis::summariseDuctMigration(runs, {});
  EXPECT_EQ(s.reached, 3);
  EXPECT_EQ(s.on_line, 3);
  EXPECT_EQ(s.failed, 0);
  EXPECT_NE(s.json.find("\"type\": \"diagonal\""), std::string::npos);
  EXPECT_NE(s.json.find("\"type\": \"face axis\""), std::string::npos);
  EXPECT_NE(s.json.find("\"r_eq_grows_with_La\": true"), std::string::npos);
  EXPECT_NEAR(number(s.json, "r", s.json.find("\"name\": \"la10\"")), 0.3, 1e-3);
  // trajectory.dat: t, y/w, z/w, r/w, a line per sample after the header.
  std::ifstream dat(runs[0].dir + "/trajectory.dat");
  std::string header, line;
  std::getline(dat, header);
  std::getline(dat, line);
  EXPECT_EQ(line, "0 0.4 0.2 " + std::to_string(std::hypot(0.4, 0.2)).substr(0, 8));
}

TEST(DuctMigrationSummary, ATrendAgainstLaIsReported) {
  TempDir tmp;
  std::vector<run::RunRecord> runs;
  runs.push_back(relaxingRun(tmp.p, "la5", 5, 0.4, 0.2, 0.4, 0.4, 100, 2000));
  runs.push_back(relaxingRun(tmp.p, "la50", 50, 0.4, 0.2, 0.1, 0.1, 100, 2000));
  const auto s = analysis::summariseDuctMigration(runs, {});
  EXPECT_NE(s.json.find("\"r_eq_grows_with_La\": false"), std::string::npos);
}

TEST(DuctMigrationSummary, UnsettledRunsAndFailuresAreReportedNotSkipped) {
  TempDir tmp;
  std::vector<run::RunRecord> runs;
  runs.push_back(relaxingRun(tmp.p, "slow", 10, 0.4, 0.2, 0.1, 0.1, 2000, 500));  // still moving at the end
  runs.push_back(relaxingRun(tmp.p, "blown", 10, 0.4, 0.2, 0.1, 0.1, 100, 50));
  runs[1].status = "failed";
  runs[1].failure = "fluid: non-finite velocity at step 900";
  const auto s = analysis::summariseDuctMigration(runs, {});
  EXPECT_EQ(s.reached, 0);
  EXPECT_EQ(s.failed, 1);
  EXPECT_NE(s.json.find("non-finite velocity at step 900"), std::string::npos);
  EXPECT_NE(s.json.find("\"equilibrium\": {\"reached\": false}"), std::string::npos);
}

TEST(DuctMigrationSummary, ErrorsAgainstAReferenceRun) {
  TempDir tmp;
  std::vector<run::RunRecord> runs;
  runs.push_back(relaxingRun(tmp.p, "fine", 10, 0.4, 0.2, 0.3, 0.3, 100, 2000, 9));
  runs.push_back(relaxingRun(tmp.p, "coarse", 10, 0.4, 0.2, 0.33, 0.33, 100, 2000, 6));  // 0.03 sqrt 2 off
  runs.push_back(relaxingRun(tmp.p, "short", 10, 0.4, 0.2, 0.3, 0.3, 100, 100, 6));      // no equilibrium
  analysis::DuctMigrationOptions opt;
  opt.reference_run = "fine";
  const auto s = analysis::summariseDuctMigration(runs, opt);
  const auto coarse = s.json.find("\"name\": \"coarse\"", s.json.find("errors_vs_reference"));
  // Each equilibrium is found while still relaxing, within max_speed * T =
  // 2e-5 w/t_ad * 100 t_ad = 2e-3 w of its limit.
  EXPECT_NEAR(number(s.json, "error_w", coarse), 0.03 * std::sqrt(2.0), 2e-3);
  const auto shortRun = s.json.find("\"name\": \"short\"", s.json.find("errors_vs_reference"));
  EXPECT_NE(s.json.find("\"compared\": \"position at the last common time\"", shortRun), std::string::npos);
  EXPECT_NEAR(number(s.json, "at_time", shortRun), 100, 1e-9);
  EXPECT_NEAR(number(s.json, "error_w", shortRun), 0, 1e-12);  // the same trajectory up to t = 100
  EXPECT_NE(s.table.find("coarse"), std::string::npos);
  opt.reference_run = "nope";
  EXPECT_THROW(analysis::summariseDuctMigration(runs, opt), std::invalid_argument);
}

TEST(DuctMigrationSummary, ErrorsBetweenRunsReleasedOnALineUseTheFittedRadialEquilibrium) {
  // The Fig. 4 speed-accuracy runs: released on the diagonal at r0 = 0.59w,
  // relaxing to r_eq = 0.58w (fine) and 0.56w (coarse) with T = 300 t_ad over
  // 600 t_ad. The stop rule calls both settled while still 0.004w or so from
  // r_eq; the fit gives the 0.02w between them exactly.
  TempDir tmp;
  const double s2 = std::sqrt(0.5);
  std::vector<run::RunRecord> runs;
  runs.push_back(relaxingRun(tmp.p, "fine", 100, 0.59 * s2, 0.59 * s2, 0.58 * s2, 0.58 * s2, 300, 600, 9));
  runs.push_back(relaxingRun(tmp.p, "coarse", 100, 0.59 * s2, 0.59 * s2, 0.56 * s2, 0.56 * s2, 300, 600, 6));
  analysis::DuctMigrationOptions opt;
  opt.reference_run = "fine";
  const auto s = analysis::summariseDuctMigration(runs, opt);
  const auto coarse = s.json.find("\"name\": \"coarse\"", s.json.find("errors_vs_reference"));
  EXPECT_NE(s.json.find("\"compared\": \"fitted radial equilibrium\"", coarse), std::string::npos);
  EXPECT_NEAR(number(s.json, "error_w", coarse), 0.02, 1e-7);
  EXPECT_NEAR(number(s.json, "r_error_w", coarse), -0.02, 1e-7);
  // Per run: the fit's r_eq and T.
  const auto runCoarse = s.json.find("\"name\": \"coarse\"");
  const auto radial = s.json.find("\"radial_approach\"", runCoarse);
  ASSERT_NE(radial, std::string::npos);
  EXPECT_NEAR(number(s.json, "r_eq", radial), 0.56, 1e-7);
  EXPECT_NEAR(number(s.json, "T_tad", radial), 300, 1e-3);
  EXPECT_NE(s.json.find("\"decided\": true", radial), std::string::npos);
  // A start off the lines carries no radial fit.
  runs.push_back(relaxingRun(tmp.p, "off", 100, 0.4, 0.2, 0.3, 0.3, 100, 2000, 6));
  const auto s3 = analysis::summariseDuctMigration(runs, opt);
  // (the last run of the list: nothing after its name is a radial fit)
  EXPECT_EQ(s3.json.find("\"radial_approach\"", s3.json.find("\"name\": \"off\"")), std::string::npos);
  // The table's fit-error column: finite for the fitted pair, NaN otherwise.
  EXPECT_NE(s3.table.find(" NaN off"), std::string::npos);
}

TEST(DuctMigrationSummary, RefusesRunsItCannotRead) {
  TempDir tmp;
  auto r = relaxingRun(tmp.p, "shear", 10, 0.4, 0.2, 0.3, 0.3, 100, 2000);
  r.scene.kind = scene::Kind::Shear;
  EXPECT_THROW(analysis::summariseDuctMigration({r}, {}), std::runtime_error);
  auto pair = relaxingRun(tmp.p, "pair", 10, 0.4, 0.2, 0.3, 0.3, 100, 2000);
  pair.capsules.push_back(pair.capsules[0]);
  EXPECT_THROW(analysis::summariseDuctMigration({pair}, {}), std::runtime_error);
}
