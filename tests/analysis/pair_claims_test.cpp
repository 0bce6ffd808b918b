// The paper's statements about settling pairs (lib/analysis/pair_claims.hpp)
// judged on synthetic sets built to agree, and to disagree where one row changes.
#include "analysis/pair_claims.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace softpair::analysis;

namespace {

PairSetRow pairRow(double la, bool stable, double z, double single_z, double omega, double gamma, double dx_eq = 2.6) {
  PairSetRow r;
  r.la = la, r.dx0_a = 3, r.z0_lead_h = 0.2, r.z0_lag_h = -0.2;
  r.d.c.stability = stable ? PairStability::Stable : PairStability::PartiallyStable;
  r.d.settled = stable;
  r.d.z_lead_eq_h = z, r.d.z_lag_eq_h = -(z == 0 ? 0 : z + 0.005), r.d.dx_eq_a = dx_eq;
  r.d.has_frequency = true, r.d.omega.omega = omega;
  r.d.has_damping = true, r.d.damping.gamma = gamma;
  r.d.t_focus_lateral = {NAN, 100, NAN};
  r.d.t_focus_axial = {NAN, 300, NAN};
  r.has_single = true, r.single_z_eq_h = single_z;
  return r;
}

// Set A built to agree with every statement.
std::vector<PairSetRow> setA() {
  return {pairRow(10, false, 0, 0, 0.10, 0.005), pairRow(15, false, 0, 0, 0.12, 0.006),
          pairRow(17, true, 0.22, 0.0, 0.14, 0.008, 2.45), pairRow(18, true, 0.24, 0.15, 0.15, 0.010),
          pairRow(36, true, 0.27, 0.24, 0.17, 0.014), pairRow(60, true, 0.29, 0.275, 0.195, 0.018),
          pairRow(90, true, 0.30, 0.29, 0.20, 0.022), pairRow(125, true, 0.305, 0.3, 0.20, 0.026)};
}
std::vector<SingleRow> singlesA() {
  return {{10, 0.2, 0.0}, {15, 0.2, 0.01}, {17, 0.2, 0.02}, {18, 0.2, 0.15}, {36, 0.2, 0.24}, {90, 0.2, 0.29}};
}

bool allAgree(const std::vector<PaperClaim>& v) {
  bool ok = true;
  for (const auto& c : v) {
    EXPECT_TRUE(c.agrees) << c.claim << ": " << c.ours;
    ok = ok && c.agrees;
  }
  return ok;
}
const PaperClaim& find(const std::vector<PaperClaim>& v, const std::string& prefix) {
  for (const auto& c : v)
    if (c.claim.rfind(prefix, 0) == 0) return c;
  ADD_FAILURE() << "no claim " << prefix;
  return v.front();
}

}  // namespace

TEST(PairClaims, RankCorrelation) {
  EXPECT_DOUBLE_EQ(rankCorrelation({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0);
  EXPECT_DOUBLE_EQ(rankCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_TRUE(std::isnan(rankCorrelation({1, 2}, {1, 2})));
  EXPECT_NEAR(rankCorrelation({1, 2, 3}, {1, 1, 2}), 0.8660254, 1e-6);  // ties take their mean rank
}

TEST(PairClaims, SofteningSetAgreesWhereBuiltToAndNotWhereChanged) {
  const auto claims = claimsAgainstLa(setA(), singlesA());
  EXPECT_GE(claims.size(), 11u);
  EXPECT_TRUE(allAgree(claims));
  EXPECT_NE(find(claims, "single-capsule critical La").ours.find("between 17 and 18"), std::string::npos);
  // a stable pair on the centreline breaks "stable pairs only off-centre"
  auto a = setA();
  a[0].d.c.stability = PairStability::Stable;
  EXPECT_FALSE(find(claimsAgainstLa(a, singlesA()), "stable pairs only off-centre").agrees);
  // the softest pair's Omega equal to the stiffest: not "about half"
  a = setA();
  a[0].d.omega.omega = 0.2;
  EXPECT_FALSE(find(claimsAgainstLa(a, singlesA()), "Omega grows").agrees);
  // gamma levelling off at the stiffest
  a = setA();
  a.back().d.damping.gamma = 0.02;
  EXPECT_FALSE(find(claimsAgainstLa(a, singlesA()), "gamma grows").agrees);
  // the single capsule off-centre already at La = 15: La_cr below 15
  auto s = singlesA();
  s[0].z_eq_h = 0.1, s[1].z_eq_h = 0.1, s[2].z_eq_h = 0.1;  // off-centre from La = 10: no switch at 18
  EXPECT_FALSE(find(claimsAgainstLa(setA(), s), "single-capsule critical La").agrees);
}

TEST(PairClaims, DistanceSetRecoversTheExponentialLaw) {
  std::vector<PairSetRow> rows;
  for (int d = 3; d <= 11; ++d) {
    PairSetRow r;
    r.la = 36, r.dx0_a = d;
    r.d.t_ax = 2 * std::exp(0.85 * d);
    r.d.first_swing_a = d <= 7 ? 0.1 * d : 0.7;
    r.d.has_frequency = true, r.d.omega.omega = 0.17;
    r.d.has_damping = true, r.d.damping.gamma = 0.015;
    r.d.t_focus_axial = {NAN, d <= 9 ? 300.0 + 10 * d : 390.0 + 200 * (d - 9), NAN};
    rows.push_back(r);
  }
  const auto claims = claimsAgainstDx0(rows);
  EXPECT_TRUE(allAgree(claims));
  EXPECT_NE(find(claims, "t_ax").ours.find("k = 0.85"), std::string::npos);
  for (auto& r : rows) r.d.t_ax = 2 * std::exp(0.5 * r.dx0_a);  // a slower law, k = 0.5
  EXPECT_FALSE(find(claimsAgainstDx0(rows), "t_ax").agrees);
}

TEST(PairClaims, LateralStartSet) {
  std::vector<PairSetRow> rows;
  for (double z : {0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45}) {
    PairSetRow r;
    r.la = 90, r.dx0_a = 3, r.z0_lead_h = z, r.z0_lag_h = -z;
    r.d.c.stability = PairStability::Stable;
    r.d.z_lead_eq_h = 0.3, r.d.z_lag_eq_h = -0.302, r.d.dx_eq_a = 3.05;
    r.d.has_frequency = true, r.d.omega.omega = 0.2 + 0.001 * z;
    r.d.has_damping = true, r.d.damping.gamma = 0.02;
    r.d.t_focus_lateral = {NAN, 50 + 1000 * std::fabs(z - 0.3), NAN};
    rows.push_back(r);
  }
  EXPECT_TRUE(allAgree(claimsAgainstZ0(rows)));
  for (auto& r : rows) r.d.z_lead_eq_h = 0.4, r.d.z_lag_eq_h = -0.4;
  EXPECT_FALSE(find(claimsAgainstZ0(rows), "La = 90: z_eq").agrees);
}

TEST(PairClaims, WeakConfinementSet) {
  // Set B built to agree: two stable pairs on opposite sides off-centre, the single off-centre.
  std::vector<PairSetRow> rows;
  for (double d : {6.0, 3.0}) {
    PairSetRow r;
    r.la = 15, r.dx0_a = d, r.z0_lead_h = 0.2, r.z0_lag_h = -0.2;
    r.d.c.stability = PairStability::Stable;
    r.d.z_lead_eq_h = 0.21, r.d.z_lag_eq_h = -0.22, r.d.dx_eq_a = 2.8;
    rows.push_back(r);
  }
  const std::vector<SingleRow> singles{{15, 0.2, 0.19}};
  auto claims = claimsAtWeakConfinement(rows, singles);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_TRUE(allAgree(claims));
  const auto& c = find(claims, "pairs from every dx0");
  EXPECT_LT(c.ours.find("dx0 3a"), c.ours.find("dx0 6a"));  // listed by dx0
  // one pair partially stable on the centreline: the claim fails
  auto b = rows;
  b[1].d.c.stability = PairStability::PartiallyStable, b[1].d.z_lead_eq_h = 0.01, b[1].d.z_lag_eq_h = -0.01;
  EXPECT_FALSE(find(claimsAtWeakConfinement(b, singles), "pairs from every dx0").agrees);
  // stable, off-centre, but both on one side: not the paper's pair
  b = rows;
  b[0].d.z_lag_eq_h = 0.22;
  EXPECT_FALSE(find(claimsAtWeakConfinement(b, singles), "pairs from every dx0").agrees);
  // the single capsule on the centreline
  EXPECT_FALSE(find(claimsAtWeakConfinement(rows, {{15, 0.2, 0.01}}), "the single capsule").agrees);
  // a single capsule still moving at its bound: not judged
  EXPECT_FALSE(find(claimsAtWeakConfinement(rows, {{15, 0.2, 0.3, false}}), "the single capsule").evaluated);
  // too few runs: not evaluated rather than judged
  claims = claimsAtWeakConfinement({rows[0]}, {});
  EXPECT_FALSE(claims[0].evaluated);
  EXPECT_FALSE(claims[1].evaluated);
}
