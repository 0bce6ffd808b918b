// Rung "duct-migration": one Skalak capsule migrating in the square duct of
// the paper's second benchmark (§3.2, Table 2, Fig. 4), run from the figure's
// own scene (reproductions/fig04/scenes/capsule_square_duct.toml).
//   quick: a = 5, 1280 faces, Re_c = 10, 150 t_ad per run (~1 min each):
//     symmetry (a capsule released on a diagonal / a face axis stays on it)
//     and the La trend's early sign (a soft capsule moves inward faster);
//   full: on the diagonal, La = 5 and 100: from a common start the soft
//     capsule moves inwards and the stiff one outwards (Schaaf & Stark 2017,
//     paper §3.2); each radial equilibrium bracketed from both sides at a = 5
//     and 6, and its shift between the two; released off the diagonal, the
//     capsule turns towards it.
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
    // (2017) put them at Re_c = 10. Released on it, a capsule stays on it by
    // symmetry and only migrates radially, which settles in hundreds of t_ad;
    // from off the line, the slow circumferential drift along the heteroclinic
    // orbit needs about 10^4 t_ad (Fig. 4 README), too long for a rung. So the
    // claim is tested in parts: (1) from one common start the soft capsule
    // moves inwards and the stiff one outwards, so r_eq(5) < r0 < r_eq(100)
    // (radial migration on the line is one-dimensional: it runs monotonically
    // to the nearest equilibrium); (2) each radial equilibrium, bracketed by a
    // start inside and one outside it, both run to the stop rule; (3) its
    // convergence between a = 5 and 6; (4) off the line, the capsule turns
    // towards the diagonal.
    const double r_common = 0.46, T_common = 100;  // w, t_ad
    const double d = 1 / std::sqrt(2.0);
    const Migration soft0 = migrate(tmp / "common_soft", "5", 5, r_common * d, r_common * d, false, T_common);
    const Migration stiff0 = migrate(tmp / "common_stiff", "5", 100, r_common * d, r_common * d, false, T_common);
    auto r_end = [](const Migration& m) { return std::hypot(m.t.y.back(), m.t.z.back()); };
    const std::string common = fmt("released on the diagonal at r0 = %.2fw, %.0f t_ad (a = 5, ", r_common, T_common) + setup;
    rep.cases.push_back({"soft_moves_inwards_from_common_start_w", soft0.failure.empty() ? r_end(soft0) - r_common : NAN, 0.0,
                         "paper section 3.2 / Schaaf & Stark (2017): r_eq grows with La; La = 5 " + common +
                             "); error = r(end) - r0",
                         fmt("r = %.4fw after %.0f t_ad; ", r_end(soft0), T_common) + where(soft0)});
    rep.cases.push_back({"stiff_moves_outwards_from_common_start_w", stiff0.failure.empty() ? r_common - r_end(stiff0) : NAN,
                         0.0, "the same, La = 100 " + common + "); error = r0 - r(end)",
                         fmt("r = %.4fw after %.0f t_ad; ", r_end(stiff0), T_common) + where(stiff0)});
    // Brackets 0.03w either side of the Fig. 4 default tier's radii (0.355w
    // and 0.575w), at most 2000 t_ad each.
    const std::vector<std::string> res = {"5", "6"};
    const std::vector<double> las = {5, 100}, r_guess = {0.355, 0.575};
    const double half_bracket = 0.03, cap = 2000;
    double mid[2][2], width[2][2];  // [la][a]
    std::string detail[2][2];
    for (std::size_t l = 0; l < las.size(); ++l)
      for (std::size_t k = 0; k < res.size(); ++k) {
        const double r_in = r_guess[l] - half_bracket, r_out = r_guess[l] + half_bracket;
        const Migration in = migrate(tmp / fmt("in_la%g_a%s", las[l], res[k].c_str()), res[k], las[l], r_in * d, r_in * d, true, cap);
        const Migration out = migrate(tmp / fmt("out_la%g_a%s", las[l], res[k].c_str()), res[k], las[l], r_out * d, r_out * d, true, cap);
        const bool ok = in.eq.reached && out.eq.reached;
        mid[l][k] = ok ? 0.5 * (in.eq.r + out.eq.r) : NAN;
        width[l][k] = ok ? out.eq.r - in.eq.r : NAN;
        detail[l][k] = fmt("from r = %.3fw: ", r_in) + equilibrium(in) + fmt("; from r = %.3fw: ", r_out) + equilibrium(out);
        rep.cases.push_back({fmt("diagonal_bracket_la%g_a%s_w", las[l], res[k].c_str()), ok ? std::fabs(width[l][k]) : NAN, 0.02,
                             fmt("the radial equilibrium on the diagonal approached from both sides (La = %g, a = %s, ",
                                 las[l], res[k].c_str()) + setup +
                                 "): the two stops (lateral speed <= 2e-5 w/t_ad over 100 t_ad, the Fig. 4 rule) must "
                                 "agree within 0.02w, the tolerance Fig. 4 is judged by; error = |r_out - r_in|",
                             detail[l][k]});
      }
    for (std::size_t k = 0; k < res.size(); ++k)
      rep.cases.push_back({"stiff_settles_farther_a" + res[k], mid[0][k] - mid[1][k], 0.0,
                           "paper section 3.2 / Schaaf & Stark (2017): r_eq grows with La; the bracketed equilibria on "
                           "the diagonal, La = 5 against La = 100 (a = " + res[k] + "); error = r_eq(5) - r_eq(100)",
                           fmt("r_eq(5) = %.4fw, r_eq(100) = %.4fw (bracket midpoints)", mid[0][k], mid[1][k])});
    for (std::size_t l = 0; l < las.size(); ++l)
      rep.cases.push_back({fmt("equilibrium_a5_vs_a6_la%g_w", las[l]), std::fabs(mid[l][1] - mid[l][0]), 0.02,
                           fmt("own convergence: the bracketed equilibrium on the diagonal at a = 5 against a = 6 (La = %g, ",
                               las[l]) + setup + "); tolerance 0.02w, the symmetry-line tolerance Fig. 4 is judged by",
                           fmt("a = 5: r_eq = %.4fw (bracket %.4fw), a = 6: r_eq = %.4fw (bracket %.4fw)", mid[l][0],
                               width[l][0], mid[l][1], width[l][1])});
    // Off the line: released at the a = 5 equilibrium radius but 15 degrees
    // off the diagonal, the capsule must turn towards it. The icosphere's own
    // asymmetry about the diagonal moves a capsule 6e-5 w in 150 t_ad (quick
    // case), about 0.01 degrees at these radii.
    const double T_drift = 300, theta0 = 30;  // t_ad; degrees from the face axis
    for (std::size_t l = 0; l < las.size(); ++l) {
      const double r0 = std::isfinite(mid[l][0]) ? mid[l][0] : r_guess[l];
      const double th0 = theta0 * M_PI / 180;
      const Migration off = migrate(tmp / fmt("drift_la%g", las[l]), "5", las[l], r0 * std::cos(th0), r0 * std::sin(th0),
                                    false, T_drift);
      const double theta_end = std::atan2(off.t.z.back(), off.t.y.back()) * 180 / M_PI;
      const double turn = theta_end - theta0;  // > 0: towards the diagonal (45 degrees)
      rep.cases.push_back({fmt("drift_towards_diagonal_la%g_deg", las[l]), off.failure.empty() ? -turn : NAN, 0.0,
                           fmt("paper section 3.2: at Re_c = 10 the equilibria lie on the diagonals (Schaaf & Stark "
                               "2017); released %.0f degrees from the face axis at r = %.4fw (the a = 5 equilibrium), "
                               "the capsule turns towards 45 degrees over %.0f t_ad (a = 5, La = %g, ",
                               theta0, r0, T_drift, las[l]) + setup + "); error = -(turn in degrees)",
                           fmt("angle %.3f -> %.3f degrees (turn %+.3f), r %.4f -> %.4fw; ", theta0, theta_end, turn, r0,
                               std::hypot(off.t.y.back(), off.t.z.back())) + where(off)});
    }
  }
  fs::remove_all(tmp);
  return rep;
}

}  // namespace softpair::validation
