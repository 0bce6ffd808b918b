// Duct-pair summary (lib/analysis/duct_pair_summary.hpp) on synthetic run
// records with known answers: the La = 1 capture claim is judged over decided
// runs only (a panel of failed runs says nothing of the share), and a run
// that counted inverted elements reports them.
#include "analysis/duct_pair_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <unistd.h>

using namespace softpair;

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path p = fs::temp_directory_path() / ("softpair_duct_pair_summary_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(p); }
  ~TempDir() { fs::remove_all(p); }
};

// A pair in the Fig. 7 duct (35a x 10a x 5a, h = 2.5a) starting dx0 = 3a
// apart at z0 = (0.2h, -0.2h), its axial distance dx(t) (a) given, the
// lateral positions fixed; outputs every 2 t_ad to t_end.
run::RunRecord pairRun(const fs::path& root, const std::string& name, double la, const std::function<double(double)>& dx,
                       double t_end, const std::string& status, const std::string& failure = "",
                       const std::string& stop_reason = "", bool inverted_columns = false) {
  run::RunRecord r;
  r.name = name;
  r.dir = (root / name).string();
  fs::create_directories(r.dir);
  r.status = status;
  r.failure = failure;
  r.stop_reason = stop_reason;
  r.scene.kind = scene::Kind::Duct;
  r.scene.reynolds = 10;
  r.scene.box = {35, 10, 5};
  r.scene.a = 8;
  r.scene.run_length = 1000;
  r.scene.stop_when = scene::StopWhen::PairDecided;
  r.scene.stop_window = 100;
  r.scene.stop_speed = 1e-3;
  const double zl = 0.2 * 2.5, zg = -0.2 * 2.5;
  for (int k = 0; k < 2; ++k) {
    scene::CapsuleSpec c;
    c.softness = la;
    c.position = {k == 0 ? 1.5 : -1.5, 0.0, k == 0 ? zl : zg};
    r.scene.capsules.push_back(c);
  }
  r.capsules.resize(2);
  for (double t = 0; t <= t_end + 1e-9; t += 2) {
    const double d = dx(t);
    for (int k = 0; k < 2; ++k) {
      auto& s = r.capsules[k];
      s["time"].push_back(t);
      s["x"].push_back(k == 0 ? 0.5 * d : -0.5 * d);
      s["y"].push_back(0);
      s["z"].push_back(k == 0 ? zl : zg);
      s["volume_rel"].push_back(1);
      if (inverted_columns) {
        s["inverted_max"].push_back(k == 1 && t > 0 ? 3 : 0);                // the lagging capsule: 3 at most
        s["inverted_step_fraction"].push_back(k == 1 && t > 0 ? 0.25 : 0);  // a quarter of its steps
      }
    }
  }
  return r;
}

// The JSON object of claim `what` in the summary.
std::string claimOf(const std::string& json, const std::string& what) {
  const auto at = json.find("{\"claim\": \"" + what + "\"");
  if (at == std::string::npos) return "";
  return json.substr(at, json.find('}', at) - at + 1);
}

const char* kLa1 = "La = 1, dx0 = 3a: share of starts that capture";

}  // namespace

TEST(DuctPairSummary, TheLa1CaptureShareIsJudgedOverDecidedRunsOnly) {
  TempDir tmp;
  // A La = 1 run that failed early, bounded: undecided, so nothing to judge.
  std::vector<run::RunRecord> runs;
  runs.push_back(pairRun(tmp.p, "la1_failed", 1, [](double t) { return 3 + 0.001 * t; }, 300, "failed",
                         "capsule 1: vertex 9 moved 0.9 lattice spacings in one step"));
  const auto only_failed = analysis::summariseDuctPairs(runs);
  const std::string c0 = claimOf(only_failed.json, kLa1);
  ASSERT_FALSE(c0.empty()) << only_failed.json;
  EXPECT_NE(c0.find("\"evaluated\": false"), std::string::npos) << c0;
  EXPECT_NE(c0.find("\"agrees\": null"), std::string::npos) << c0;
  // Add a settled capture (stable from 0 t_ad at 3a) and a scatter (the
  // leader runs away at 0.1a per t_ad, past 10a by 70 t_ad): 1 of 2 decided
  // runs capture, 0.5, not within 0.1 of the paper's 0.9.
  runs.push_back(pairRun(tmp.p, "la1_capture", 1, [](double) { return 3.0; }, 200, "finished", "",
                         "pair decided: capture"));
  runs.push_back(pairRun(tmp.p, "la1_scatter", 1, [](double t) { return 3 + 0.1 * t; }, 80, "finished", "",
                         "pair decided: scatter"));
  const auto decided = analysis::summariseDuctPairs(runs);
  const std::string c1 = claimOf(decided.json, kLa1);
  ASSERT_FALSE(c1.empty()) << decided.json;
  EXPECT_EQ(c1.find("\"evaluated\": false"), std::string::npos) << c1;
  EXPECT_NE(c1.find("\"ours\": 0.5,"), std::string::npos) << c1;
  EXPECT_NE(c1.find("\"agrees\": false"), std::string::npos) << c1;
  EXPECT_NE(c1.find("over its 2 decided runs"), std::string::npos) << c1;
}

TEST(DuctPairSummary, InvertedElementsAreReportedForRunsThatCountThem) {
  TempDir tmp;
  std::vector<run::RunRecord> runs;
  runs.push_back(pairRun(tmp.p, "counted", 10, [](double) { return 3.0; }, 200, "finished", "", "pair decided: capture",
                         true));
  runs.push_back(pairRun(tmp.p, "plain", 10, [](double) { return 3.0; }, 200, "finished", "", "pair decided: capture"));
  const std::string json = analysis::summariseDuctPairs(runs).json;
  const auto counted = json.find("{\"name\": \"counted\""), plain = json.find("{\"name\": \"plain\"");
  ASSERT_NE(counted, std::string::npos);
  ASSERT_NE(plain, std::string::npos);
  const std::string rc = json.substr(counted, plain - counted), rp = json.substr(plain, json.find("\"map_a\"", plain) - plain);
  EXPECT_NE(rc.find("\"inverted_elements\": {\"max\": 3, \"step_fraction\": 0.25}"), std::string::npos) << rc;
  EXPECT_EQ(rp.find("inverted_elements"), std::string::npos) << rp;
}

// The number after "key": in json (NaN if absent).
double numberAfter(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? NAN : std::stod(json.substr(at + key.size() + 4));
}

TEST(DuctPairSummary, TheApproachLawIsFittedOnPairsApartAtTheBoundAndPredictsALongerRun) {
  TempDir tmp;
  // La = 10 pairs closing in on the law d|dx|/dt = -v5 exp(-k (|dx| - 5a)) (v5 = 8e-4 a per t_ad,
  // k = 0.6 per a): exp(k (|dx| - 5)) = exp(k (d0 - 5)) - k v5 t. Three run the map's 1000 t_ad,
  // one (from 6a, 5.49a at 1000 t_ad) is lengthened to 3000 t_ad and crosses 4.5a at 2252 t_ad.
  const double v5 = 8e-4, k = 0.6;
  const auto law = [&](double d0) { return [=](double t) { return 5 + std::log(std::exp(k * (d0 - 5)) - k * v5 * t) / k; }; };
  std::vector<run::RunRecord> runs;
  for (double d0 : {7.0, 8.0, 9.0})
    runs.push_back(pairRun(tmp.p, "apart" + std::to_string(int(d0)), 10, law(d0), 1000, "finished"));
  runs.push_back(pairRun(tmp.p, "longer", 10, law(6.0), 3000, "finished"));
  runs.back().scene.run_length = 3000;
  // and a capture within reach from the start: not apart, not fitted
  runs.push_back(pairRun(tmp.p, "captured", 10, [](double) { return 3.0; }, 200, "finished", "", "pair decided: capture"));
  const std::string json = analysis::summariseDuctPairs(runs).json;
  const auto lawAt = json.find("\"approach_law\"");
  ASSERT_NE(lawAt, std::string::npos) << json;
  const std::string l = json.substr(lawAt, json.find("\"panels\"", lawAt) - lawAt);
  EXPECT_EQ(numberAfter(l, "runs"), 4) << l;
  EXPECT_EQ(numberAfter(l, "windows"), 20) << l;  // five windows of 100 t_ad in 500-1000 t_ad each
  EXPECT_NEAR(numberAfter(l, "k_per_a") / k, 1, 1e-3) << l;
  EXPECT_NEAR(numberAfter(l, "v_ref_a_per_tad") / v5, 1, 1e-3) << l;
  const auto longer = json.find("{\"name\": \"longer\"");
  const std::string r = json.substr(longer, json.find("{\"name\": \"captured\"") - longer);
  const double predicted = numberAfter(r, "t_cross_predicted"), crossed = numberAfter(r, "t_cross");
  EXPECT_NEAR(crossed, 2252, 2) << r;  // the exact solution, to the output interval
  EXPECT_NEAR(predicted, crossed, 4) << r;
  const auto cap = json.find("{\"name\": \"captured\"");
  EXPECT_EQ(json.substr(cap, json.find("}}", cap) - cap).find("\"approach\""), std::string::npos);
}
