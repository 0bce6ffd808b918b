// Rung "membrane": capsule mechanics without fluid (issue 3). Forces against
// -grad E, balance, rigid motions, the uniaxial-tension closed forms, isotropic
// inflation, and the bending energy of refined icospheres. See README.md here.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "membrane/capsule.hpp"
#include "membrane/checks.hpp"
#include "membrane/mesh.hpp"
#include "rung.hpp"

namespace softpair::validation {
namespace {

using namespace membrane;


CapsuleParams paramsFor(LawKind law, double kappa_b) {
  CapsuleParams p;
  p.law = law == LawKind::NeoHookean ? ElasticLaw::neoHookean(1.0) : ElasticLaw::skalak(1.0, 2.0);
  p.kappa_b = kappa_b;
  return p;
}

// max |F - F_fd| / max |F| on a stretched, randomly perturbed 1280-face icosphere.
void forceCases(Report& rep) {
  for (LawKind law : {LawKind::NeoHookean, LawKind::Skalak}) {
    const Capsule cap(icosphere(3, 1.0), paramsFor(law, 0.01));
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(0, 0) = 1.3;
    A(2, 2) = 0.85;
    A(0, 2) = 0.1;
    const auto x = checks::perturbed(checks::affine(cap.restMesh().vertices, A), 0.01);
    std::vector<Vec3> F(x.size(), Vec3::Zero());
    cap.addForces(x, F);
    const auto Ffd = checks::fdForces([&](const std::vector<Vec3>& y) { return cap.energies(y).total(); }, x, 1e-6);
    double diff = 0;
    for (std::size_t i = 0; i < F.size(); ++i) diff = std::max(diff, (F[i] - Ffd[i]).norm());
    const double fmax = checks::maxNorm(F);
    const std::string tag = std::string(name(law)) + (law == LawKind::Skalak ? "_C2" : "") + "_with_bending";
    rep.cases.push_back({"force_vs_fd_" + tag, diff / fmax, 1e-6,
                         "central differences of the discrete energy, h = 1e-6, 1280 faces (issue 3: 1e-6)", ""});
    const Vec3 net = checks::netForce(F);
    const Vec3 torque = checks::netTorque(x, F, Vec3::Zero());
    rep.cases.push_back({"net_force_" + tag, net.norm() / fmax, 1e-10, "sum of nodal forces / largest nodal force", ""});
    rep.cases.push_back({"net_torque_" + tag, torque.norm() / fmax, 1e-10,
                         "sum of x cross F / largest nodal force (radius 1)", ""});
    // Rigid motion of the rest shape: no force.
    auto y = checks::affine(cap.restMesh().vertices, checks::rotation(0.7, Vec3(1, 2, 3)));
    for (auto& v : y) v += Vec3(5, -3, 2);
    std::vector<Vec3> G(y.size(), Vec3::Zero());
    cap.addForces(y, G);
    rep.cases.push_back({"rigid_motion_" + tag, checks::maxNorm(G) / fmax, 1e-10,
                         "largest force after a rotation and translation of the rest shape / forces above", ""});
  }
}

// Uniaxial tension of one element with T2 = 0 (Barthes-Biesel, Diaz & Dhenin
// 2002): neo-Hookean lambda2 = lambda1^(-1/2), T1/Gs = (l1^3 - 1)/l1^(3/2);
// Skalak lambda2^2 = (1 + C l1^2)/(1 + C l1^4), T1 = (Gs/l2)[l1(l1^2 - 1) + C l1 l2^2 (l1^2 l2^2 - 1)].
void uniaxialCases(Report& rep) {
  const Vec3 X0(0, 0, 0), X1(1, 0, 0), X2(0.3, 0.8, 0);
  for (LawKind law : {LawKind::NeoHookean, LawKind::Skalak}) {
    const ElasticLaw L = law == LawKind::NeoHookean ? ElasticLaw::neoHookean(3.0) : ElasticLaw::skalak(3.0, 6.0);
    const double Gs = L.shearModulus(), C = 2.0;
    double err_l2 = 0, err_t1 = 0;
    for (double l1 = 1.05; l1 <= 2.0001; l1 += 0.05) {
      const double l2 = checks::lateralStretch(L, X0, X1, X2, l1);
      const double T1 = checks::stretchTensions(L, X0, X1, X2, l1, l2).T1;
      double l2a, T1a;
      if (law == LawKind::NeoHookean) {
        l2a = 1 / std::sqrt(l1);
        T1a = Gs * (l1 * l1 * l1 - 1) / std::pow(l1, 1.5);
      } else {
        l2a = std::sqrt((1 + C * l1 * l1) / (1 + C * std::pow(l1, 4)));
        T1a = Gs / l2a * (l1 * (l1 * l1 - 1) + C * l1 * l2a * l2a * (l1 * l1 * l2a * l2a - 1));
      }
      err_l2 = std::max(err_l2, std::fabs(l2 / l2a - 1));
      err_t1 = std::max(err_t1, std::fabs(T1 / T1a - 1));
    }
    const std::string tag = std::string(name(law)) + (law == LawKind::Skalak ? "_C2" : "");
    rep.cases.push_back({"uniaxial_lambda2_" + tag, err_l2, 0.01,
                         "closed-form lateral stretch, lambda1 in [1.05, 2] (issue 3: 1 %)", ""});
    rep.cases.push_back({"uniaxial_T1_" + tag, err_t1, 0.01,
                         "closed-form tension per deformed length, lambda1 in [1.05, 2] (issue 3: 1 %)", ""});
  }
}

// Isotropic inflation by lambda: I1 = 2(lambda^2 - 1), I2 = lambda^4 - 1, E = A_mesh w.
void inflationCases(Report& rep) {
  for (LawKind law : {LawKind::NeoHookean, LawKind::Skalak}) {
    const Capsule cap(icosphere(4, 1.0), paramsFor(law, 0.0));
    const double lam = 1.5;
    const auto x = checks::affine(cap.restMesh().vertices, lam * Eigen::Matrix3d::Identity());
    const double I1 = 2 * (lam * lam - 1), I2 = std::pow(lam, 4) - 1;
    const double w = cap.params().law.energyDensity(I1, I2);
    const double E = cap.energies(x).elastic;
    const double sphere = 4 * std::numbers::pi * w;
    rep.cases.push_back({"inflation_energy_" + std::string(name(law)), std::fabs(E / (cap.restArea() * w) - 1), 1e-12,
                         "isotropic inflation lambda = 1.5: E = A_mesh w(2(l^2-1), l^4-1) exactly (5120 faces)",
                         fmt("E/(4 pi a^2 w) - 1 = %.3e (the inscribed mesh's area deficit)", E / sphere - 1)});
  }
}

// Bending energy of icospheres with H0 = 0 against the continuum 8 pi kappa_b.
void bendingCases(Report& rep) {
  for (int k : {3, 4, 5}) {
    const Mesh m = icosphere(k, 1.0);
    CapsuleParams p = paramsFor(LawKind::Skalak, 1.0);
    p.bending_reference = BendingReference::Flat;
    const Capsule cap(m, p);
    const double ratio = cap.energies().bending / (8 * std::numbers::pi);
    rep.cases.push_back({fmt("bending_sphere_%g_faces", double(m.faces.size())), std::fabs(ratio - 1), 0.04,
                         "dihedral model sqrt(3) kb sum theta^2 vs 8 pi kb (issue 3: within 4 %; the model gives "
                         "about +3.5 % on icospheres)",
                         fmt("E/(8 pi kb) = %.5f", ratio)});
  }
}

}  // namespace

Report runMembraneRung(bool quick) {
  Report rep;
  rep.rung = "membrane";
  rep.quick = quick;
  forceCases(rep);
  uniaxialCases(rep);
  inflationCases(rep);
  bendingCases(rep);
  return rep;
}

}  // namespace softpair::validation
