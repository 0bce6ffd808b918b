// Rung "duct-migration": one Skalak capsule migrating in the square duct of
// the paper's second benchmark (§3.2, Table 2, Fig. 4), run from the figure's
// own scene (reproductions/fig04/scenes/capsule_square_duct.toml).
//   quick: a = 5, 1280 faces, Re_c = 10, 150 t_ad per run (~1 min each):
//     symmetry (a capsule released on a diagonal / a face axis stays on it)
//     and the La trend's early sign (a soft capsule moves inward faster);
//   full: released on the diagonal, to lateral equilibrium, La = 5 and 100 at
//     a = 5 and 6: the stiff capsule settles farther from the centre (Schaaf
//     & Stark 2017, paper §3.2) and each equilibrium moves by less than a
//     stated amount between the two resolutions; released off the diagonal,
//     the capsule turns towards it.
// See README.md here for each case's reference, tolerance and measured numbers.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "analysis/duct_migration_summary.hpp"
#include "analysis/migration.hpp"
#include "rung.hpp"
#include "run/run_record.hpp"
#include "run/scene_run.hpp"
#include "scene/scene.hpp"

namespace softpair::validation {

namespace {

namespace fs = std::filesystem;

struct Migration {
  analysis::CrossSectionTrajectory t;  // / w
  analysis::Equilibrium eq;
  run::RunSummary summary;
  std::string failure;
};

// One run of the Fig. 4 scene; (y, z) start in units of w.
Migration migrate(const fs::path& dir, const std::string& a, double la, double y_w, double z_w, bool to_equilibrium,
                  double advection_times) {
  const std::string scene_file = std::string(SOFTPAIR_SOURCE_DIR) + "/reproductions/fig04/scenes/capsule_square_duct.toml";
  const double w_over_a = 5;  // 2w = 10a (the scene's box)
  std::vector<std::string> overrides = {"numerics.a=" + a, "capsule.0.faces=1280", "flow.Re_c=10",
                                        fmt("capsule.0.La=%g", la),
                                        // the figure's volume penalty, kV = 1000 rho nu^2 / a^2 (its sweep.toml)
                                        fmt("capsule.0.kappa_v=%g", 1000 / la),
                                        fmt("capsule.0.position=[0.0, %.17g, %.17g]", y_w * w_over_a, z_w * w_over_a),
                                        fmt("run.advection_times=%g", advection_times)};
  if (!to_equilibrium) overrides.push_back("run.stop_when=\"never\"");
  const scene::Scene s = scene::loadScene(scene_file, overrides);
  const scene::Derived d = scene::derive(s);
  run::RunOptions opt;
  opt.overrides = overrides;
  Migration m;
  m.summary = run::runScene(s, d, dir.string(), opt);
  m.failure = m.summary.failure;
  const auto record = run::loadRunRecord(dir.string());
  m.t = analysis::crossSectionTrajectory(record);
  m.eq = analysis::findEquilibrium(m.t, analysis::runCriterion(record));
  return m;
}

std::string where(const Migration& m) {
  return fmt("(y, z) = (%.4f, %.4f)w at t = %.0f t_ad, %ld steps, %.0f s", m.t.y.back(), m.t.z.back(), m.t.t.back(),
             m.summary.steps, m.summary.wall_seconds) +
         (m.failure.empty() ? "" : ", failure: " + m.failure);
}

std::string equilibrium(const Migration& m) {
  if (!m.eq.reached) return "no equilibrium; end " + where(m);
  return fmt("equilibrium (%.4f, %.4f)w, r = %.4fw, %s (off by %.4fw), from t = %.0f t_ad; ", m.eq.y, m.eq.z, m.eq.r,
             analysis::name(m.eq.type), m.eq.off_line, m.eq.t_reached) +
         where(m);
}

}  // namespace

Report runDuctMigrationRung(bool quick) {
  Report rep;
  rep.rung = "duct-migration";
  rep.quick = quick;
  const fs::path tmp = fs::temp_directory_path() / ("softpair_duct_migration_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const std::string setup = "Skalak kappa_alpha = 2, kappa_b = 0.00287, Re_c = 10, square duct 10a x 10a x 40a, 1280 faces";
  if (quick) {
    const std::string a = "5";
    const double T = 150;
    // Symmetry: the duct and the flow are symmetric about the face axes and
    // the diagonals, so is the icosphere about the coordinate planes (not
    // about the diagonal planes: its y <-> z image is another mesh). A
    // capsule on such a line has no force off it.
    const Migration diag = migrate(tmp / "diagonal", a, 10, 0.3, 0.3, false, T);
    double off_diag = 0;
    for (std::size_t i = 0; i < diag.t.t.size(); ++i)
      off_diag = std::max(off_diag, std::fabs(std::fabs(diag.t.y[i]) - std::fabs(diag.t.z[i])) / std::sqrt(2.0));
    rep.cases.push_back({"diagonal_stays_on_diagonal_w", diag.failure.empty() ? off_diag : NAN, 5e-4,
                         "symmetry of duct and flow about the diagonal y = z; tolerance 5e-4 w: the icosphere is not "
                         "symmetric about that plane, which moved it 6.2e-5 w in 150 t_ad (a = 5, " + setup + ")",
                         fmt("largest distance from the diagonal over %.0f t_ad: %.2e w; ", T, off_diag) + where(diag)});
    const Migration face = migrate(tmp / "face", a, 10, 0.4, 0.0, false, T);
    double off_face = 0;
    for (double z : face.t.z) off_face = std::max(off_face, std::fabs(z));
    rep.cases.push_back({"face_axis_stays_on_axis_w", face.failure.empty() ? off_face : NAN, 1e-6,
                         "mirror symmetry about z = 0, which the lattice (the plane half-way between nodes) and the "
                         "icosphere share: what is left is round-off (FP32 populations; measured 1.4e-8 w in 150 t_ad; "
                         "a = 5, " + setup + ")",
                         fmt("largest |z| over %.0f t_ad: %.2e w; ", T, off_face) + where(face)});
    // The La trend (paper §3.2, Schaaf & Stark 2017): softer capsules settle
    // nearer the centre. From the same start, the soft one's distance from
    // the axis falls faster from the first t_ad on (its deformation-induced
    // lift points inward); the quick rung checks that sign, the full rung the
    // equilibria.
    const Migration soft = migrate(tmp / "soft", a, 5, 0.4, 0.2, false, T);
    const Migration stiff = migrate(tmp / "stiff", a, 100, 0.4, 0.2, false, T);
    const double r_soft = std::hypot(soft.t.y.back(), soft.t.z.back());
    const double r_stiff = std::hypot(stiff.t.y.back(), stiff.t.z.back());
    const double margin = r_stiff - r_soft;  // > 0 expected
    rep.cases.push_back({"soft_nearer_centre_than_stiff", soft.failure.empty() && stiff.failure.empty() ? -margin : NAN, 0.0,
                         "paper section 3.2 / Schaaf & Stark (2017): the equilibrium moves away from the centre as La "
                         "grows; here its early sign: r(La = 5) < r(La = 100) after 150 t_ad from (0.4, 0.2)w (a = 5, " +
                             setup + "); error = r_soft - r_stiff",
                         fmt("r(La = 5) = %.4fw, r(La = 100) = %.4fw after %.0f t_ad; start r = %.4fw", r_soft, r_stiff,
                             T, std::hypot(0.4, 0.2))});
  } else {
    // Equilibria on the diagonal, where the paper (§3.2) and Schaaf & Stark
    // (2017) put them at Re_c = 10: released on it, a capsule stays on it by
    // symmetry and only migrates radially, which settles in hundreds of t_ad;
    // reached from off the line, the slow circumferential drift along the
    // heteroclinic orbit needs about 10^4 t_ad (Fig. 4 README), too long for
    // a rung. So the rung splits the claim: the radial equilibrium on the
    // diagonal (La trend, resolution), and the drift's direction off it.
    // Starts near each La's radius at the Fig. 4 default tier (r = 0.36w and
    // 0.55w at a = 6), so that the stop rule ends the runs early.
    const std::vector<std::string> res = {"5", "6"};
    const double start_soft = 0.25, start_stiff = 0.40;  // y = z, / w
    const double cap = 2000;                              // t_ad, at most
    std::vector<Migration> soft, stiff;
    for (const auto& a : res) {
      soft.push_back(migrate(tmp / ("soft_a" + a), a, 5, start_soft, start_soft, true, cap));
      stiff.push_back(migrate(tmp / ("stiff_a" + a), a, 100, start_stiff, start_stiff, true, cap));
    }
    for (std::size_t k = 0; k < res.size(); ++k) {
      const bool ok = soft[k].eq.reached && stiff[k].eq.reached;
      rep.cases.push_back({"stiff_settles_farther_a" + res[k], ok ? soft[k].eq.r - stiff[k].eq.r : NAN, 0.0,
                           "paper section 3.2 / Schaaf & Stark (2017): r_eq grows with La; La = 5 against La = 100 on "
                           "the diagonal (a = " + res[k] + ", " + setup + "); error = r_eq(5) - r_eq(100)",
                           "La = 5: " + equilibrium(soft[k]) + "; La = 100: " + equilibrium(stiff[k])});
    }
    for (const auto* set : {&soft, &stiff}) {
      const auto& m = *set;
      const bool ok = m[0].eq.reached && m[1].eq.reached;
      const double shift = ok ? std::hypot(m[1].eq.y - m[0].eq.y, m[1].eq.z - m[0].eq.z) : NAN;
      const char* la = set == &soft ? "5" : "100";
      rep.cases.push_back({std::string("equilibrium_a5_vs_a6_la") + la + "_w", shift, 0.02,
                           std::string("own convergence: the equilibrium on the diagonal at a = 5 against a = 6 (La = ") +
                               la + ", " + setup + "); tolerance 0.02w, the symmetry-line tolerance Fig. 4 is judged by",
                           "a = 5: " + equilibrium(m[0]) + "; a = 6: " + equilibrium(m[1])});
    }
    // The drift off the line: released at the a = 5 equilibrium radius but
    // 15 degrees off the diagonal, the capsule must turn towards it. The
    // icosphere's own asymmetry about the diagonal moves a capsule 6e-5 w in
    // 150 t_ad (quick case), about 0.01 degrees at these radii: any drift
    // well above that is the flow's.
    const double T_drift = 300, theta0 = 30;  // t_ad; degrees from the face axis
    for (const auto* set : {&soft, &stiff}) {
      const Migration& on = (*set)[0];
      const double r0 = on.eq.reached ? on.eq.r : std::hypot(on.t.y.back(), on.t.z.back());
      const double la = set == &soft ? 5 : 100;
      const double th0 = theta0 * M_PI / 180;
      const Migration off = migrate(tmp / fmt("drift_la%g", la), "5", la, r0 * std::cos(th0), r0 * std::sin(th0), false,
                                    T_drift);
      const double theta_end = std::atan2(off.t.z.back(), off.t.y.back()) * 180 / M_PI;
      const double turn = theta_end - theta0;  // > 0: towards the diagonal (45 degrees)
      rep.cases.push_back({fmt("drift_towards_diagonal_la%g_deg", la), off.failure.empty() ? -turn : NAN, 0.0,
                           fmt("paper section 3.2: at Re_c = 10 the equilibria lie on the diagonals (Schaaf & Stark "
                               "2017); released %.0f degrees from the face axis at r = %.4fw (the a = 5 equilibrium), "
                               "the capsule turns towards 45 degrees over %.0f t_ad (a = 5, La = %g, ",
                               theta0, r0, T_drift, la) + setup + "); error = -(turn in degrees)",
                           fmt("angle %.3f -> %.3f degrees (turn %+.3f), r %.4f -> %.4fw; ", theta0, theta_end, turn, r0,
                               std::hypot(off.t.y.back(), off.t.z.back())) + where(off)});
    }
  }
  fs::remove_all(tmp);
  return rep;
}

}  // namespace softpair::validation
