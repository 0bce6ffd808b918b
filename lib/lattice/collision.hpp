#pragma once
// Per-node collision kernels: small pure functions on the 19 populations of one
// node, so they can be tested alone and inlined into the fused stream-collide
// loops. Populations are stored shifted, g_i = f_i - w_i (rho0 = 1), which keeps
// FP32 round-off small (the rest state is g = 0); moments and equilibria below
// are written for the shifted values.
//
// Forcing: Guo, Zheng & Shi, Phys. Rev. E 65 046308 (2002): the velocity is
// u = (sum_i f_i c_i + F/2)/rho and the source term is
// S_i = w_i [3 (c_i - u).F + 9 (c_i.u)(c_i.F)], applied with (1 - omega/2).
// For TRT its symmetric and antisymmetric parts are relaxed with omega+ and omega-.
#include "lattice/d3q19.hpp"

namespace softpair::lattice {

#if defined(__GNUC__)
#define SOFTPAIR_INLINE inline __attribute__((always_inline))
#else
#define SOFTPAIR_INLINE inline
#endif

enum class CollisionKind { BGK, TRT };

// Relaxation rates for one run: BGK uses omega_plus only.
template <class R>
struct Relaxation {
  R omega_plus;   // 1/tau, sets the shear viscosity nu = cs2 (tau - 1/2), paper eq. (9)
  R omega_minus;  // TRT only: from the magic parameter Lambda
};

// TRT: Lambda = (1/omega+ - 1/2)(1/omega- - 1/2) (Ginzburg et al. 2008).
inline double trtOmegaMinus(double tau, double magic) { return 1.0 / (magic / (tau - 0.5) + 0.5); }

template <class R>
struct Moments {
  R rho, ux, uy, uz;  // density and Guo half-force velocity
};

template <class R>
SOFTPAIR_INLINE Moments<R> moments(const R* g, R fx, R fy, R fz) {
  R drho = 0;
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) drho += g[i];
  // sum_i w_i c_i = 0, so the shift does not enter the momentum.
  const R jx = (g[1] - g[2]) + (g[7] - g[8]) + (g[9] - g[10]) + (g[11] - g[12]) + (g[13] - g[14]);
  const R jy = (g[3] - g[4]) + (g[7] - g[8]) - (g[9] - g[10]) + (g[15] - g[16]) + (g[17] - g[18]);
  const R jz = (g[5] - g[6]) + (g[11] - g[12]) - (g[13] - g[14]) + (g[15] - g[16]) - (g[17] - g[18]);
  const R rho = R(1) + drho;
  const R inv = R(1) / rho;
  return {rho, (jx + R(0.5) * fx) * inv, (jy + R(0.5) * fy) * inv, (jz + R(0.5) * fz) * inv};
}

// Shifted equilibrium g_i^eq = f_i^eq - w_i, second order in u.
template <class R>
SOFTPAIR_INLINE R equilibriumShifted(int i, R rho, R ux, R uy, R uz) {
  const R cu = R(c[i][0]) * ux + R(c[i][1]) * uy + R(c[i][2]) * uz;
  const R uu = ux * ux + uy * uy + uz * uz;
  return R(w[i]) * ((rho - R(1)) + rho * (R(3) * cu + R(4.5) * cu * cu - R(1.5) * uu));
}

// One BGK collision with Guo forcing, in place on g[0..18].
template <class R>
SOFTPAIR_INLINE void collideBGK(R* g, R fx, R fy, R fz, R omega) {
  const Moments<R> m = moments(g, fx, fy, fz);
  const R uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const R uF = m.ux * fx + m.uy * fy + m.uz * fz;
  const R sfac = R(1) - R(0.5) * omega;
  const R base = (m.rho - R(1)) - R(1.5) * m.rho * uu;  // equilibrium terms even in c
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    const R cu = R(c[i][0]) * m.ux + R(c[i][1]) * m.uy + R(c[i][2]) * m.uz;
    const R cF = R(c[i][0]) * fx + R(c[i][1]) * fy + R(c[i][2]) * fz;
    const R geq = R(w[i]) * (base + m.rho * (R(3) * cu + R(4.5) * cu * cu));
    const R src = R(w[i]) * (R(3) * (cF - uF) + R(9) * cu * cF);
    g[i] = g[i] - omega * (g[i] - geq) + sfac * src;
  }
}

// One TRT collision with Guo forcing, in place, working on opposite pairs.
template <class R>
SOFTPAIR_INLINE void collideTRT(R* g, R fx, R fy, R fz, R omega_p, R omega_m) {
  const Moments<R> m = moments(g, fx, fy, fz);
  const R uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const R uF = m.ux * fx + m.uy * fy + m.uz * fz;
  const R sp = R(1) - R(0.5) * omega_p, sm = R(1) - R(0.5) * omega_m;
  const R base = (m.rho - R(1)) - R(1.5) * m.rho * uu;
  g[0] = g[0] - omega_p * (g[0] - R(w[0]) * base) + sp * R(w[0]) * (R(-3) * uF);
#pragma GCC unroll 9
  for (int k = 1; k < Q; k += 2) {
    const R cu = R(c[k][0]) * m.ux + R(c[k][1]) * m.uy + R(c[k][2]) * m.uz;
    const R cF = R(c[k][0]) * fx + R(c[k][1]) * fy + R(c[k][2]) * fz;
    const R wk = R(w[k]);
    const R eq_p = wk * (base + R(4.5) * m.rho * cu * cu);
    const R eq_m = wk * (R(3) * m.rho * cu);
    const R src_p = wk * (R(9) * cu * cF - R(3) * uF);
    const R src_m = wk * (R(3) * cF);
    const R gp = R(0.5) * (g[k] + g[k + 1]);
    const R gm = R(0.5) * (g[k] - g[k + 1]);
    const R dp = -omega_p * (gp - eq_p) + sp * src_p;
    const R dm = -omega_m * (gm - eq_m) + sm * src_m;
    g[k] = g[k] + dp + dm;
    g[k + 1] = g[k + 1] + dp - dm;
  }
}

}  // namespace softpair::lattice
