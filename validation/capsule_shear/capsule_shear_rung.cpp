// Rung "capsule-shear": one initially spherical capsule in wall-bounded simple
// shear at small particle Reynolds number; steady Taylor deformation D in the
// shear plane against small-deformation theory (Barthes-Biesel & Rallison
// 1981: D = 25/4 Ca for neo-Hookean, 6 Ca for Skalak C = 2, Ca -> 0) and the
// digitised Ramanujan & Pozrikidis (1998) curves (data/reference/capsule_shear).
// See README.md here for the setup, the tolerances and the measured numbers.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/curve.hpp"
#include "membrane/capsule.hpp"
#include "membrane/mesh.hpp"
#include "membrane/volume.hpp"
#include "rung.hpp"
#include "run/capsule_flow.hpp"

namespace softpair::validation {
namespace {

struct ShearCase {
  membrane::LawKind law;
  double ca;
  double a;        // capsule radius in lattice spacings
  int icosphere;   // subdivision level: 3 -> 1280 faces, 4 -> 5120
  double box_in_a; // cubic box edge in units of a (walls in z)
  double strain;   // run length in gamma_dot t
  // Averaging window for the steady D, in gamma_dot t; window_lo < 0: the last
  // 20 % of the strain.
  double window_lo = -1, window_hi = -1;
};

struct ShearResult {
  double D_steady = 0, D_drift = 0, angle_deg = 0, volume_drift = 0, wall_s = 0;
  long steps = 0, nodes = 0;
};

// Re_p = gamma_dot a^2 / nu (paper eq. 4) is held at 0.05 with tau = 1.
ShearResult runShear(const ShearCase& sc) {
  const double re_p = 0.05, tau = 1.0, nu = (tau - 0.5) / 3;
  const long n = std::lround(sc.box_in_a * sc.a);
  const double gamma_dot = re_p * nu / (sc.a * sc.a);
  const double uw = 0.5 * gamma_dot * n;  // walls at z = -1/2 and n - 1/2
  boundary::Box box = boundary::periodicBox(n, n, n);
  box.setWalls(2, {-uw, 0, 0}, {uw, 0, 0});
  lattice::FluidParams fp;
  fp.tau = tau;
  fp.force_field = true;
  auto fluid = lattice::Fluid::create(box, fp);
  const double zc = 0.5 * (n - 1);
  fluid->initialise([&](long, long, long z, double& rho, lattice::Vec3& u) {
    rho = 1;
    u = {gamma_dot * (z - zc), 0, 0};  // start from the established shear flow
  });
  const double kappa_s = nu * gamma_dot * sc.a / sc.ca;  // paper eq. (6), rho = 1
  membrane::CapsuleParams cp;
  cp.law = sc.law == membrane::LawKind::NeoHookean ? membrane::ElasticLaw::neoHookean(kappa_s)
                                                   : membrane::ElasticLaw::skalak(kappa_s, 2 * kappa_s);
  const membrane::Vec3 centre(0.5 * (n - 1), 0.5 * (n - 1), zc);
  std::vector<membrane::Capsule> caps;
  caps.emplace_back(membrane::icosphere(sc.icosphere, sc.a, centre), cp);
  run::CapsuleFlow flow(std::move(fluid), std::move(caps), run::CapsuleFlowParams{});
  const long steps = std::lround(sc.strain / gamma_dot);
  const long every = std::max(1L, steps / 200);
  std::vector<double> t, D, angle;
  ShearResult r;
  const auto& cap = flow.capsules()[0];
  const double V0 = cap.restVolume();
  double vmax = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (flow.time() < steps) {
    flow.run(every);
    const auto m = membrane::volumeMoments(cap.positions(), cap.restMesh().faces);
    const auto td = membrane::taylorDeformation(m, membrane::Vec3(1, 0, 0), membrane::Vec3(0, 0, 1));
    t.push_back(flow.time() * gamma_dot);
    D.push_back(td.D);
    angle.push_back(td.inclination * 180 / 3.141592653589793);
    vmax = std::max(vmax, std::fabs(m.volume / V0 - 1));
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Steady value: mean over the window (default the last 20 % of the strain);
  // drift: last minus that mean, or with a window the mean of its second half
  // against its first, relative (a plateau left mid-window shows there).
  const double lo = sc.window_lo < 0 ? 0.8 * t.back() : sc.window_lo;
  const double hi = sc.window_lo < 0 ? t.back() : sc.window_hi;
  double s = 0, sa = 0, s1 = 0, s2 = 0;
  int cnt = 0, c1 = 0, c2 = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= lo - 1e-9 && t[k] <= hi + 1e-9) {
      s += D[k];
      sa += angle[k];
      ++cnt;
      if (t[k] < 0.5 * (lo + hi)) s1 += D[k], ++c1;
      else s2 += D[k], ++c2;
    }
  r.D_steady = s / cnt;
  r.angle_deg = sa / cnt;
  r.D_drift = sc.window_lo < 0 ? std::fabs(D.back() - r.D_steady) : std::fabs((s2 / c2) / (s1 / c1) - 1);
  r.volume_drift = vmax;
  r.steps = flow.time();
  r.nodes = n * n * n;
  return r;
}

// Last value of a digitised curve (its steady state).
double referenceSteady(const std::string& file) { return analysis::readCurveCsv(file).y.back(); }


// The linear regime (issue 15; README "The effective radius"): at Ca = 0.003
// small-deformation theory D = 25/4 Ca (Barthes-Biesel & Rallison 1981) is
// exact up to O(Ca), and the capsule behaves as one of radius a + delta (the
// IB's smeared interface): Ca_eff = Ca (1 + delta/a), so
// D/(25/4 Ca) = r_inf (1 + delta/a). The steady D is the mean over the plateau
// gamma_dot t in [0.5, 1.3]: before 0.5 the flow around the capsule is still
// developing (viscous time Re_p/gamma_dot = 0.05 strain units, membrane
// relaxation ~ Ca), and after about 1.5 a bending-free capsule at this Ca can
// leave its plateau (buckling of the compressed equator, Lac et al. 2004;
// design/pitfalls.md, "Capsules at very small Ca").
constexpr double kLinearCa = 0.003, kPlateauLo = 0.5, kPlateauHi = 1.3;
// The hydrodynamic radius excess of the 3-point kernel measured independently
// from the settling speed of a stiff capsule in a periodic cube
// (radius/README.md; data/results/capsule_shear/radius/settle/summary.json):
// cases k3_a6_box8 (a = 6, 1280 faces) and k3_a12_box8 (a = 12, 5120 faces), both
// with a mean mesh edge of 0.9 dx, as the rung's runs.
constexpr double kDeltaSettleA6 = 0.449, kDeltaSettleA12 = 0.406;

void linearRegimeCases(Report& rep, bool quick, double box) {
  const double theory = 25.0 / 4 * kLinearCa;
  auto run = [&](double a, int mesh) {
    return runShear({membrane::LawKind::NeoHookean, kLinearCa, a, mesh, box, kPlateauHi, kPlateauLo, kPlateauHi});
  };
  auto detail = [&](double a, int mesh, const ShearResult& r) {
    return fmt("a = %g, %g faces: D = %.5f, D/(25/4 Ca) = %.4f (plateau drift %.1e), inclination %.1f deg, max "
               "volume change %.1e, %g steps, %.0f s",
               a, 20.0 * std::pow(4.0, mesh), r.D_steady, r.D_steady / theory, r.D_drift, r.angle_deg, r.volume_drift,
               double(r.steps), r.wall_s);
  };
  // Each resolution against 1 + delta(a)/a with the settling delta at the same
  // a and mesh edge (0.9 dx). 1.5 %: the theory's O(Ca) error at Ca = 0.003
  // (<= 0.5 %: R&P's D/(25/4 Ca) is 0.96 at Ca = 0.025), the 10a box's
  // confinement (+0.4-0.5 %, box study at a = 6, README), delta's own spread of
  // +-0.02 dx (box, Re and lattice-position checks of the settling study: 0.3 %
  // at a = 6) and the plateau's drift (0.1 %). Measured: 0.7 % (a = 6), 0.1 % (a = 12).
  auto againstDrag = [&](double a, int mesh, double delta, const ShearResult& r) {
    const double expect = 1 + delta / a, q = r.D_steady / theory;
    rep.cases.push_back({fmt("neo_hookean_ca0.003_D_over_theory_a%g", a), std::fabs(q / expect - 1), 0.015,
                         fmt("D/(25/4 Ca) against 1 + delta/a = %.4f, delta = %.3f dx from the settling capsule (same "
                             "a and mesh edge, 3-point kernel); Ca = 0.003, box %ga, Re_p = 0.05, plateau gamma_dot t "
                             "0.5-1.3",
                             expect, delta, box),
                         detail(a, mesh, r)});
  };
  const ShearResult r6 = run(6, 3);
  againstDrag(6, 3, kDeltaSettleA6, r6);
  if (quick) return;
  const ShearResult r12 = run(12, 4);
  againstDrag(12, 4, kDeltaSettleA12, r12);
  // The a -> infinity limit through both points, r = r_inf (1 + delta/a), with
  // the same mesh edge at both (delta grows as the mesh gets denser against the
  // lattice, radius/README.md). 2 %: the theory's O(Ca) error (<= 0.5 %) and
  // the box's confinement (<= 0.5 %) as above, plus the bias of a two-point 1/a
  // extrapolation when delta itself varies with a (settling: 0.449 dx at
  // a = 6, 0.406 at a = 12, which puts the limit 0.7 % low) and the plateau
  // drift (0.2 %).
  const double q6 = r6.D_steady / theory, q12 = r12.D_steady / theory;
  const double r_inf = (12 * q12 - 6 * q6) / (12 - 6), delta = (q6 - r_inf) * 6 / r_inf;
  rep.cases.push_back({"neo_hookean_ca0.003_D_extrapolated", std::fabs(r_inf - 1), 0.02,
                       fmt("a -> infinity limit of D/(25/4 Ca) from a = 6 and 12 (D = 25/4 Ca r_inf (1 + delta/a)) "
                           "against 1 (Barthes-Biesel & Rallison 1981); Ca = 0.003, mesh edge 0.9 dx, box %ga, "
                           "Re_p = 0.05",
                           box),
                       fmt("r_inf = %.4f, delta = %.3f dx (the same fit to the settling radii: r_inf = 0.993, "
                           "delta = 0.496 dx)",
                           r_inf, delta)});
}

}  // namespace

Report runCapsuleShearRung(bool quick) {
  Report rep;
  rep.rung = "capsule-shear";
  rep.quick = quick;
  const std::string ref_dir = std::string(SOFTPAIR_SOURCE_DIR) + "/data/reference/capsule_shear/";
  const double a = quick ? 6 : 8;
  const int mesh = quick ? 3 : 4;
  const double box = 10;  // a: walls at +-5a
  struct Target {
    double ca, strain, reference, tolerance;
    std::string source;
  };
  const double tol_rp = quick ? 0.10 : 0.06, tol_theory = quick ? 0.10 : 0.08;
  std::vector<Target> targets = {
      {0.0125, 6, 25.0 / 4 * 0.0125, tol_theory, "small-deformation theory D = 25/4 Ca (Barthes-Biesel & Rallison 1981)"},
      {0.05, 8, referenceSteady(ref_dir + "ramanujan_pozrikidis_1998_ca0.05.csv"), tol_rp,
       "Ramanujan & Pozrikidis (1998), digitised steady D"},
      {0.1, 8, referenceSteady(ref_dir + "ramanujan_pozrikidis_1998_ca0.1.csv"), tol_rp,
       "Ramanujan & Pozrikidis (1998), digitised steady D"}};
  if (quick) targets.erase(targets.begin());  // CI: the two Ramanujan & Pozrikidis cases
  for (const auto& tg : targets) {
    const ShearResult r = runShear({membrane::LawKind::NeoHookean, tg.ca, a, mesh, box, tg.strain});
    const double err = std::fabs(r.D_steady / tg.reference - 1);
    rep.cases.push_back({fmt("neo_hookean_ca%.4g_D", tg.ca), err, tg.tolerance,
                         tg.source + fmt(", reference D = %.4f; a = %g, %g faces, box %ga, Re_p = 0.05", tg.reference,
                                         a, 20.0 * std::pow(4.0, mesh), box),
                         fmt("D = %.4f (drift over last 20%% of strain %.1e), inclination %.1f deg, max volume "
                             "change %.2e, ",
                             r.D_steady, r.D_drift, r.angle_deg, r.volume_drift) +
                             fmt("%g steps on %g nodes, %.0f s", double(r.steps), double(r.nodes), r.wall_s)});
  }
  linearRegimeCases(rep, quick, box);
  return rep;
}

}  // namespace softpair::validation
