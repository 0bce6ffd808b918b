// Rung "shear-pair": the capsule pair in wall-bounded shear of the paper's
// first benchmark (§3.1, Table 1, Fig. 2). Doddi & Bagchi (2008) and the paper
// find passing trajectories at low Re_p and reversing ones at higher Re_p, the
// transition between Re_p = 0.375 and 0.575. The rung runs the figure's own
// scene (reproductions/fig02/scenes/pair_shear.toml) through the scene runner
// and classifies each trajectory with analysis::analysePair.
//   quick: a = 4.8, 1280 faces, Re_p = 0.125 and 0.75 (far from the transition)
//   full:  a = 6.4, 1280 faces, Re_p = 0.375 and 0.575 (either side of it)
// See README.md here for what each case asserts and the measured numbers.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "analysis/shear_pair_summary.hpp"
#include "rung.hpp"
#include "run/run_record.hpp"
#include "run/scene_run.hpp"
#include "scene/scene.hpp"

namespace softpair::validation {

Report runShearPairRung(bool quick) {
  Report rep;
  rep.rung = "shear-pair";
  rep.quick = quick;
  namespace fs = std::filesystem;
  const std::string scene_file = std::string(SOFTPAIR_SOURCE_DIR) + "/reproductions/fig02/scenes/pair_shear.toml";
  const std::string a = quick ? "4.8" : "6.4";
  // Long enough for both outcomes to be decided: the closest approach comes
  // at gamma_dot t ~ 6-8 reversing, ~ 12 passing at Re_p = 0.125 but 17-18
  // at Re_p = 0.375 (a = 6.4, reproductions/fig02/README.md), whose pass
  // (dx changing sign) the full rung must see: strain 16 quick, 24 full.
  const std::vector<double> re_p = quick ? std::vector<double>{0.125, 0.75} : std::vector<double>{0.375, 0.575};
  const fs::path tmp = fs::temp_directory_path() / ("softpair_shear_pair_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  for (double re : re_p) {
    std::vector<std::string> overrides = {"numerics.a=" + a, "capsule.0.faces=1280", "capsule.1.faces=1280",
                                          std::string("run.strain=") + (quick ? "16.0" : "24.0"), "flow.Re_p=" + fmt("%g", re)};
    const scene::Scene s = scene::loadScene(scene_file, overrides);
    const scene::Derived d = scene::derive(s);
    const std::string dir = (tmp / fmt("re%g", re)).string();
    run::RunOptions opt;
    opt.overrides = overrides;
    const auto summary = run::runScene(s, d, dir, opt);
    const auto record = run::loadRunRecord(dir);
    const auto p = analysis::analysePair(analysis::pairTrajectory(record));
    const auto expected = analysis::expectedOutcome(re);
    const bool ok = summary.failure.empty() && p.outcome == expected;
    rep.cases.push_back(
        {fmt("re%g_", re) + analysis::name(expected), ok ? 0.0 : 1.0, 0.0,
         "paper section 3.1 and Doddi & Bagchi (2008): passing for Re_p <= 0.375, reversing for Re_p >= 0.575; "
         "neo-Hookean, Ca = 0.025, kappa_b = 0.00287, Table 1 start, a = " + a + ", 1280 faces, box 12.5a",
         "outcome " + analysis::name(p.outcome) +
             fmt(", closest |dx| = %.3fa at strain %.2f, dz at strain %.2f = %.3fa, max |z| = %.3fa, tau = %.4f, "
                 "Ma = %.3f, %ld steps, %.0f s",
                 p.min_abs_dx, p.strain_at_min, p.window_end, p.final_dz, p.max_abs_z, s.fluid.tau, d.mach,
                 summary.steps, summary.wall_seconds) +
             (summary.failure.empty() ? "" : ", failure: " + summary.failure)});
  }
  fs::remove_all(tmp);
  return rep;
}

}  // namespace softpair::validation
