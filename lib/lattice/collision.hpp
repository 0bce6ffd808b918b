#pragma once
// Per-node collision kernels: small pure functions on the 19 populations of one
// node (or of a vector of nodes: R may be a scalar or a GCC vector type, so the
// same source is tested alone and inlined into the fused stream-collide loop).
// Populations are stored shifted, g_i = f_i - w_i (rho0 = 1), which keeps FP32
// round-off small (the rest state is g = 0); moments and equilibria below are
// written for the shifted values.
//
// Forcing: Guo, Zheng & Shi, Phys. Rev. E 65 046308 (2002): the velocity is
// u = (sum_i f_i c_i + F/2)/rho and the source term is
// S_i = w_i [3 (c_i - u).F + 9 (c_i.u)(c_i.F)], applied with (1 - omega/2).
// For TRT its symmetric and antisymmetric parts are relaxed with omega+ and omega-.
#include <type_traits>
#include <utility>

#include "lattice/d3q19.hpp"

namespace softpair::lattice {

#if defined(__GNUC__)
#define SOFTPAIR_INLINE inline __attribute__((always_inline))
#define SOFTPAIR_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SOFTPAIR_INLINE inline
#define SOFTPAIR_INLINE_LAMBDA
#endif

enum class CollisionKind { BGK, TRT };

// TRT: Lambda = (1/omega+ - 1/2)(1/omega- - 1/2) (Ginzburg et al. 2008).
inline double trtOmegaMinus(double tau, double magic) { return 1.0 / (magic / (tau - 0.5) + 0.5); }

namespace detail {
template <class R>
struct ScalarOf {
  using type = std::remove_cvref_t<decltype(std::declval<R>()[0])>;
};
template <>
struct ScalarOf<double> {
  using type = double;
};
template <>
struct ScalarOf<float> {
  using type = float;
};

template <int C, class R>
SOFTPAIR_INLINE R signedPart(const R& v) {
  if constexpr (C > 0) return v;
  else return -v;
}

// c_I . (x, y, z) without multiplications by 0 and 1 (D3Q19 has at most two
// non-zero components per velocity).
template <int I, class R>
SOFTPAIR_INLINE R cdot(const R& x, const R& y, const R& z) {
  constexpr int cx = c[I][0], cy = c[I][1], cz = c[I][2];
  if constexpr (cx != 0 && cy != 0) return signedPart<cx>(x) + signedPart<cy>(y);
  else if constexpr (cx != 0 && cz != 0) return signedPart<cx>(x) + signedPart<cz>(z);
  else if constexpr (cy != 0 && cz != 0) return signedPart<cy>(y) + signedPart<cz>(z);
  else if constexpr (cx != 0) return signedPart<cx>(x);
  else if constexpr (cy != 0) return signedPart<cy>(y);
  else return signedPart<cz>(z);
}

template <class F, int... K>
SOFTPAIR_INLINE void forPairs(F&& f, std::integer_sequence<int, K...>) {
  (f.template operator()<2 * K + 1>(), ...);
}
}  // namespace detail

template <class R>
using ScalarOf = typename detail::ScalarOf<R>::type;

template <class R>
struct Moments {
  R rho, ux, uy, uz;  // density and Guo half-force velocity
  R drho;             // rho - 1, summed from the shifted populations (exact where 1 + drho would round)
};

template <class R>
SOFTPAIR_INLINE Moments<R> moments(const R* g, R fx, R fy, R fz) {
  using S = ScalarOf<R>;
  // Pairwise sums keep the order fixed and short.
  const R drho = ((g[0] + (g[1] + g[2])) + ((g[3] + g[4]) + (g[5] + g[6]))) +
                 (((g[7] + g[8]) + (g[9] + g[10])) + ((g[11] + g[12]) + (g[13] + g[14]))) +
                 ((g[15] + g[16]) + (g[17] + g[18]));
  // sum_i w_i c_i = 0, so the shift does not enter the momentum.
  const R jx = (g[1] - g[2]) + (g[7] - g[8]) + (g[9] - g[10]) + (g[11] - g[12]) + (g[13] - g[14]);
  const R jy = (g[3] - g[4]) + (g[7] - g[8]) - (g[9] - g[10]) + (g[15] - g[16]) + (g[17] - g[18]);
  const R jz = (g[5] - g[6]) + (g[11] - g[12]) - (g[13] - g[14]) + (g[15] - g[16]) - (g[17] - g[18]);
  const R rho = S(1) + drho;
  const R inv = S(1) / rho;
  return {rho, (jx + S(0.5) * fx) * inv, (jy + S(0.5) * fy) * inv, (jz + S(0.5) * fz) * inv, drho};
}

// Shifted equilibrium g_i^eq = f_i^eq - w_i, second order in u.
template <class R>
SOFTPAIR_INLINE R equilibriumShifted(int i, R rho, R ux, R uy, R uz) {
  const R cu = R(c[i][0]) * ux + R(c[i][1]) * uy + R(c[i][2]) * uz;
  const R uu = ux * ux + uy * uy + uz * uz;
  return R(w[i]) * ((rho - R(1)) + rho * (R(3) * cu + R(4.5) * cu * cu - R(1.5) * uu));
}

// One BGK (Trt = false) or TRT collision with Guo forcing, in place on
// g[0..18], working on opposite pairs (k, k+1). For BGK both rates are
// omega_p; for TRT omega_m relaxes the odd (antisymmetric) part.
//
// The sums are regrouped so that a pair costs 12 vector operations (BGK) in
// place of 21: the fluid sweep is bound by arithmetic as much as by memory on
// 2-core hosts (data/bench/README.md, session 5). With t = omega rho (c.u) and
// cF = c.F, the even and odd parts of omega g^eq + (1 - omega/2) S are
//   P = w [omega base - 3 s uF] + 4.5 w (c.u) (t + 2 s cF),  M = 3 w (t + s cF),
// base = (rho - 1) - 1.5 rho u.u, s = 1 - omega/2 (the terms of
// equilibriumShifted and of the Guo source, Guo et al. 2002), and
// g_k <- (1 - omega) g_k + P + M, g_k+1 <- (1 - omega) g_k+1 + P - M.
//
// `done` is called as done.template operator()<K>() once g[K] (and, for K > 0,
// g[K + 1]) hold their post-collision values, so that a caller can store them
// while the rest of the node is still being collided (fewer live registers).
template <bool Trt, class R, class Done>
SOFTPAIR_INLINE void collideThen(R* g, R fx, R fy, R fz, ScalarOf<R> omega_p, ScalarOf<R> omega_m, Done&& done) {
  using S = ScalarOf<R>;
  const Moments<R> m = moments(g, fx, fy, fz);
  const R uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const R uF = m.ux * fx + m.uy * fy + m.uz * fz;
  const S sp = S(1) - S(0.5) * omega_p, sm = S(1) - S(0.5) * omega_m;
  const R base = m.drho - S(1.5) * m.rho * uu;  // equilibrium terms even in c
  const R b0 = omega_p * base - (S(3) * sp) * uF;  // omega w base + s w (-3 uF), per unit weight
  const R b_axis = S(w[1]) * b0, b_diag = S(w[7]) * b0;
  const R orho_p = omega_p * m.rho, orho_m = omega_m * m.rho;
  const S keep_p = S(1) - omega_p;
  g[0] = keep_p * g[0] + S(w[0]) * b0;
  done.template operator()<0>();
  detail::forPairs(
      [&]<int K>() SOFTPAIR_INLINE_LAMBDA {
        constexpr S wk = S(w[K]);
        const R cu = detail::cdot<K>(m.ux, m.uy, m.uz);
        const R cF = detail::cdot<K>(fx, fy, fz);
        const R t = orho_p * cu;
        const R p = (K < 7 ? b_axis : b_diag) + (S(4.5) * wk * cu) * (t + S(2) * sp * cF);
        if constexpr (Trt) {
          // TRT: P relaxes with omega+, and M = 3 w (omega- rho (c.u) + s- cF) with omega-.
          const R mm = (S(3) * wk) * (orho_m * cu + sm * cF);
          const R dp = p - (S(0.5) * omega_p) * (g[K] + g[K + 1]);
          const R dm = mm - (S(0.5) * omega_m) * (g[K] - g[K + 1]);
          g[K] = g[K] + dp + dm;
          g[K + 1] = g[K + 1] + dp - dm;
        } else {
          const R mm = (S(3) * wk) * (t + sp * cF);
          g[K] = keep_p * g[K] + (p + mm);
          g[K + 1] = keep_p * g[K + 1] + (p - mm);
        }
        done.template operator()<K>();
      },
      std::make_integer_sequence<int, (Q - 1) / 2>{});
}

template <bool Trt, class R>
SOFTPAIR_INLINE void collide(R* g, R fx, R fy, R fz, ScalarOf<R> omega_p, ScalarOf<R> omega_m) {
  collideThen<Trt>(g, fx, fy, fz, omega_p, omega_m, []<int K>() {});
}

template <class R>
SOFTPAIR_INLINE void collideBGK(R* g, R fx, R fy, R fz, ScalarOf<R> omega) {
  collide<false>(g, fx, fy, fz, omega, omega);
}
template <class R>
SOFTPAIR_INLINE void collideTRT(R* g, R fx, R fy, R fz, ScalarOf<R> omega_p, ScalarOf<R> omega_m) {
  collide<true>(g, fx, fy, fz, omega_p, omega_m);
}

}  // namespace softpair::lattice
