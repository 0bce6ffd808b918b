#pragma once
// How a captured pair settles (paper §4.3-4.5, Figs. 9-19): the equilibria,
// the axial attraction time, the oscillation of the axial distance (its
// frequency and damping) and the focusing times, from one pair's series;
// and a single capsule's lateral equilibrium. Pure functions on time series
// (analysis/pair_trajectory.hpp, analysis/oscillation.hpp).
#include <array>
#include <cmath>
#include <vector>

#include "analysis/oscillation.hpp"
#include "analysis/pair_trajectory.hpp"

namespace softpair::analysis {

struct PairDynamicsOptions {
  double min_swing_a = 0.02;  // extrema of dx (a): smaller swings are output noise, not oscillation
  double skip_periods = 2;    // the damping fit ignores the first two periods (the paper)
  // Focusing tolerances, equal in absolute size laterally and axially (paper
  // Fig. 12c; Fig. 19 uses the middle one, dx_eq +- 0.05a and z_eq +- 0.02h).
  std::array<double, 3> focus_tol_a{0.025, 0.05, 0.1};
};

struct PairDynamics {
  PairClass c;                   // the trajectory type (classifyPair at the run's end)
  bool settled = false;          // a stable pair: the equilibria below are its settled values
  double z_lead_eq_h = 0, z_lag_eq_h = 0, dx_eq_a = 0;  // else the last window's means
  double t_ax = NAN, dx_at_t_ax_a = NAN;                // first minimum of dx (NaN: none)
  double first_swing_a = NAN;    // the oscillation's first swing: max of dx after t_ax minus dx(t_ax)
  int extrema = 0;               // of dx after t_ax
  bool has_frequency = false;
  Frequency omega;               // of dx from t_ax on (periods between extrema; FFT check)
  bool has_damping = false;
  DampingFit damping;            // of dx's extrema from t_ax on, first two periods skipped
  // Focusing times (t_ad) for each tolerance: lateral of the leading capsule
  // (|z_lead - z_lead_eq| <= tol/(h/a)), axial (|dx - dx_eq| <= tol); NaN
  // where the series ends outside the band.
  std::array<double, 3> t_focus_lateral{NAN, NAN, NAN}, t_focus_axial{NAN, NAN, NAN};
};

// `at_end`: the run reached its maximum length (classifyPair's meaning).
PairDynamics pairDynamics(const PairSeries& s, const PairCriteria& c, bool at_end, const PairDynamicsOptions& o = {});

}  // namespace softpair::analysis
