#pragma once
// The trajectory type of a capsule pair in a duct (paper §4.2, Table 3,
// Figs. 6-7): pass, swap or neither, then capture or scatter, and for a
// capture whether the pair becomes stable or stays partially stable.
// Pure functions on time series. Axial positions in units of a (unwrapped
// along the periodic x: a capsule that laps the box keeps counting), lateral
// positions in units of the duct's half-height h, time in advection times.
#include <string>
#include <vector>

namespace softpair::analysis {

struct PairSeries {
  std::vector<double> t;                // t / t_ad, increasing
  std::vector<double> x_lead_a, x_lag_a;  // centroid x / a of the initially leading (downstream) and lagging capsule
  std::vector<double> z_lead_h, z_lag_h;  // centroid z / h from the mid-plane z = 0
};

// Documented thresholds (README of reproductions/fig07).
struct PairCriteria {
  double box_length_a = 0;        // L / a of the periodic duct (required): the nearest image is |dx| <= L/2
  // Scatter: the nearest-image axial distance reaches this (units of a). It
  // must exceed every start (7a in Fig. 7) and stay below L/2, so that
  // neither the partner nor its image is in reach.
  double scatter_distance_a = 10;
  // Pass: the axial order flips, dx = x_lead - x_lag below -pass_margin_a.
  double pass_margin_a = 0.05;
  // Swap: the distance from the centreline exchanges, d = |z_lag| - |z_lead|
  // goes from <= -swap_margin_h (the lagging capsule nearer the centre, so
  // faster, approaching) to >= +swap_margin_h, before any pass and with the
  // pair within scatter distance. The reverse change (a lagging capsule
  // migrating in from farther out) is lateral migration, not a swap.
  double swap_margin_h = 0.05;
  // Stable: from some time on dx, z_lead and z_lag all change by at most
  // settle_speed (a per t_ad; lateral speeds converted to a with h_over_a)
  // between outputs, for settle_window t_ad.
  double settle_window = 100;
  double settle_speed_a = 1e-3;
  double h_over_a = 0;            // h / a (required): lateral speeds in the same units as axial ones (paper Fig. 12c)
  // Interaction range (units of h): a pair that settles, or ends bounded and
  // not closing in, farther apart than this is scattered, frozen apart, not
  // captured. Two soft capsules both on the centreline move at nearly one
  // speed and stop separating wherever they are (closing in only slowly,
  // PairClass::closing_in); 2h is the duct's height, over which the
  // disturbance of a particle in a channel decays to a few per cent
  // (exp(-pi x / 2h) in Stokes flow between plates). Captured pairs end at
  // 2.5-3.5a = 1-1.4h (paper Fig. 8).
  double interaction_range_h = 2;
  // Converging at the end (the paper's "stable": the distance "becomes
  // constant after some time", Table 3): a pair not yet settled at its
  // maximum length whose |dx| still rings about a constant with a decaying
  // amplitude. Over the last convergeWindow() t_ad (or the last four extrema,
  // below), the extrema of |dx|
  // (swings of at least converge_min_swing_a) are fitted with
  // A exp(-gamma (t - t0)) + dx_eq (analysis/oscillation.hpp, fitDamping):
  // converging when there are at least 4, gamma exceeds 3 standard errors
  // and the amplitude halves or more over the window (gamma W >= ln 2:
  // La = 90 pairs ring at gamma = 5.6e-3, set C's at 3.3e-3; fig09, fig14
  // READMEs). A bounded pair that wanders, drifts or rings undamped is
  // partially stable. Also converged: |dx| and both z stay within a band
  // of converge_band_a (z in units of a) over that window, a constant up to
  // the jitter the lattice leaves in the capsules' centroids (+-0.001a at
  // a = 8, where the speed rule between outputs 2 t_ad apart can fail for
  // ever: Fig. 9's La = 36 and 125 pairs at 2000 t_ad, fig09 README).
  // The window is set in h / U_max, the time the duct's shear sets (relative
  // speed of two capsules ~ (U/h) dz): 200 h/U = 500 t_ad at chi = a/h = 0.4,
  // where it was chosen; 1000 t_ad at chi = 0.2 (Fig. 11), whose pairs ring
  // with periods of 130 h/U against 170 h/U at chi = 0.4, La = 15 (fig11 README).
  double converge_window_hu = 200;
  double convergeWindow() const { return converge_window_hu * h_over_a; }  // t_ad (t_ad = a / U_max)
  // A ring with fewer than four extrema in the window is fitted over its last
  // four if they lie within this many windows (the amplitude must then halve
  // over their span): Fig. 11's pairs ring with a period of 650 t_ad = 130
  // h/U, so four extrema (1.5 periods) need 195 h/U, as long as the window.
  double converge_window_max_factor = 3;
  double converge_min_swing_a = 0.005;
  double converge_band_a = 0.005;
  // Partially stable pairs are stable laterally, not axially (paper §5, item
  // 2): a bounded pair neither settled nor converging at its maximum length
  // is partially stable only if both z stay within this band (units of h)
  // over the last convergeWindow(); one still migrating laterally is
  // undecided (it may yet settle, swap or scatter). The La = 100 map start
  // with both capsules on the centreline, an unstable equilibrium there,
  // leaves it on round-off only after 1200-1600 t_ad: at a 2000 t_ad bound
  // its z had moved by 0.24h over the last 500 t_ad (run to 4000 t_ad, it
  // settles as a stable pair), where the La = 10 map's 33 partially stable
  // pairs move by at most 0.017h (fig07 README, session 24). The band is the
  // swap margin, the classifier's lateral resolution.
  double partial_lateral_band_h = 0.05;
  void validate() const;          // throws std::invalid_argument naming the field
};

enum class PairType { Undecided, SwapScatter, PassScatter, Capture, Scatter, SwapCapture, PassCapture };
enum class PairStability { None, Stable, PartiallyStable };
const char* name(PairType t);       // "swap & scatter", ...
const char* name(PairStability s);  // "stable", "partially stable", "-"
bool isCapture(PairType t);

struct PairClass {
  PairType type = PairType::Undecided;
  PairStability stability = PairStability::None;
  bool decided = false;        // the type (and a capture's stability) can no longer change
  double t_decided = 0;        // first output at which it was decided
  double t_pass = -1, t_swap = -1, t_scatter = -1;  // first time of each event, -1 never
  double dx0_a = 0;            // the start: x_lead - x_lag
  double dx_end_a = 0;         // nearest-image x_lead - x_lag at the last output
  // The whole classified series' nearest-image |dx|: its extremes, and whether
  // the lagging capsule ever approached (|dx| below dx0 - 0.1a) — a pair that
  // only drifted apart and then froze (both capsules on the centreline, as
  // soft capsules end) is a capture by the distance rule but never interacted closely.
  double dx_min_a = 0, dx_max_a = 0;
  bool approached = false;
  // Scattered by the interaction range: settled (or bounded at the end)
  // beyond it, not by reaching the scatter distance.
  bool frozen_apart = false;
  // At the end beyond the interaction range but closing in, |dx| falling
  // faster than settle_speed over the last window: undecided, not frozen
  // apart (Table 3's scatter is a distance that grows; the La = 10 map's
  // centreline pairs close in at 1e-4 to 7e-4 a per t_ad at 5-9a, faster
  // the closer they are: the slow first phase of pair formation, paper §4.4;
  // fig07 README, session 28).
  bool closing_in = false;
  // Stable pairs: means over the settled window.
  double t_settled = -1, dx_eq_a = 0, z_lead_eq_h = 0, z_lag_eq_h = 0;
  // The nearest-image distance |dx| over the last settle_window of the
  // series (the whole series if shorter): mean, extremes and least-squares
  // trend, to say how far a pair is from settled or how widely a partially
  // stable one wanders.
  double tail_dx_mean_a = 0, tail_dx_min_a = 0, tail_dx_max_a = 0, tail_dx_slope = 0;  // a; a per t_ad
  // The larger of z_lead's and z_lag's range (max - min, units of h) over the
  // last convergeWindow() (the whole series if shorter); set only at the end,
  // for a pair within reach neither settled nor converging (partially stable
  // or, beyond partial_lateral_band_h, undecided); 0 otherwise.
  double tail_z_range_h = 0;
  // Stable because converging at the end (not settled by the speed rule):
  // the fit's damping rate (per t_ad) and its standard error; dx_eq_a is
  // then the fitted constant, z_*_eq_h the last window's means.
  bool converging = false;
  double converge_gamma = 0, converge_gamma_err = 0;
  double converge_span = 0;    // t_ad judged: the window, or the last four extrema's span when longer
  std::string reason;          // one line: what decided it
};

// Classifies the series so far. With at_end = false (a running simulation)
// an undecided answer means "not yet": scatter is decided when the distance
// reaches scatter_distance_a, a capture when it has settled. With at_end =
// true (the run reached its maximum length) a pair still within reach is a
// capture, partially stable unless settled or converging (a pair settled, bounded or
// still separating beyond the interaction range is a scatter, frozen_apart); its type
// stays Undecided only when the axial distance is still growing to a new maximum
// over the last window within the interaction range (it may yet scatter), when it
// is beyond the range but closing in faster than settle_speed (closing_in: it may
// yet be captured), when a
// pair neither settled nor converging still migrates laterally (z beyond
// partial_lateral_band_h over the last convergence window), or when the
// series is shorter than one window.
// Throws std::invalid_argument on series of unequal length, fewer than 2
// samples, time not increasing, or a start that is not leading first.
PairClass classifyPair(const PairSeries& s, const PairCriteria& c, bool at_end);

// Nearest periodic image of an axial separation dx in a box of length L.
double nearestImage(double dx, double box_length);

}  // namespace softpair::analysis
