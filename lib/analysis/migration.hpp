#pragma once
// Lateral migration of a capsule in a duct (paper §3.2, Fig. 4): from the
// centroid's cross-section trajectory, when and where it reaches a lateral
// equilibrium, and which symmetry line of the cross-section that lies on.
// Pure functions on time series; positions in units of the duct half-width w
// (square duct: w = h), time in advection times t_ad.
#include <cmath>
#include <string>
#include <vector>

namespace softpair::analysis {

struct CrossSectionTrajectory {
  std::vector<double> t;     // t / t_ad, increasing
  std::vector<double> y, z;  // centroid / w, from the duct axis
};

// Lateral equilibrium: reached at the first sample t_i from which the lateral
// speed |d(y, z)/dt| (finite differences between consecutive samples) stays
// at or below `max_speed` (w per t_ad) to the end of the series, which must
// extend to t_i + window at least. (A capsule that pauses and moves on, as on
// the slow part of a heteroclinic orbit, is not settled.) Evaluated at each
// output of a run, the first decision comes at t_i + window. The position is
// the mean over [t_i, t_i + window].
struct EquilibriumCriterion {
  double window = 50;       // advection times
  double max_speed = 2e-5;  // w per advection time
  void validate() const;    // throws std::invalid_argument naming the field
};

// Where an equilibrium lies in the square cross-section: on the centre
// (r < tol), a face axis (|y| or |z| < tol: towards a face centre), a
// diagonal (||y| - |z|| / sqrt 2 < tol), or elsewhere (none within tol).
enum class EquilibriumType { Centre, FaceAxis, Diagonal, Other };
const char* name(EquilibriumType t);

struct Equilibrium {
  bool reached = false;
  double t_reached = 0;        // t / t_ad at the start of the settled window
  double y = 0, z = 0, r = 0;  // position / w and its distance from the axis
  EquilibriumType type = EquilibriumType::Other;
  double off_line = 0;         // distance / w to the nearest symmetry line of its type
  double max_speed_seen = 0;   // largest lateral speed in the settled window (w / t_ad)
};

// Throws std::invalid_argument on series of unequal length, fewer than 3
// samples, or t not increasing.
Equilibrium findEquilibrium(const CrossSectionTrajectory& tr, const EquilibriumCriterion& c, double line_tol = 0.02);

// The type of a position (y, z) / w with the tolerance of findEquilibrium,
// and its distance to the nearest line of that type.
EquilibriumType classifyPosition(double y, double z, double tol, double* off_line = nullptr);

// The slow, circumferential part of the migration (the heteroclinic orbit,
// Nakagawa et al. 2015), to say which symmetry line a capsule is heading for
// when it has not reached one. With theta in [0, pi/4] the angle of (|y|, |z|)
// from the nearer face axis, the square's reflections about the face axes
// and the diagonals make the angular speed on a circle odd about both kinds
// of line: dtheta/dt = sum_n b_n sin(4 n theta). Its leading mode,
// dtheta/dt = A sin 4theta, integrates to ln tan 2theta = ln tan 2theta0 + 4 A t,
// a straight line in t, fitted (gsl_fit_linear) over the tail: A > 0 heads
// for the diagonal, A < 0 for the face axis. An equilibrium off the lines
// would need the higher modes (the approach slows before a line): the fit's
// A over the tail's first and second halves must then differ.
struct AngularDriftOptions {
  double tail_fraction = 0.5;  // the last half of the series (in time)
  // The tail's r within this fraction of r at the end: on the slow manifold,
  // which is no circle (Fig. 4a's two La = 10 starts: r = 0.41w at 28 deg,
  // 0.43w at 38 deg), after the fast radial migration.
  double radial_band = 0.1;
  double min_r = 0.1;          // w: nearer the centre the angle means little
  double line_tol = 0.02;      // w: "on a line" (findEquilibrium's tolerance)
  void validate() const;       // throws std::invalid_argument naming the field
};

struct AngularDrift {
  bool fitted = false;
  std::string reason;                // why not fitted, or what it found
  double r_end = 0, theta_end = 0;   // w, rad (theta from the nearer face axis)
  double A = 0, A_err = 0;           // per t_ad, and its standard error
  double A_first = 0, A_second = 0;  // the same over the tail's two halves
  double r2 = 0;                     // of the line fit of ln tan 2theta
  double t_from = 0;                 // t_ad: the tail's start
  // The line the drift heads for, and the extra time (t_ad from the end)
  // until within line_tol of it (0 when already there, or for the centre).
  EquilibriumType heading = EquilibriumType::Other;
  double t_to_line = 0;
};

// Throws std::invalid_argument on series of unequal length, fewer than 3
// samples or time not increasing. Near the centre (r_end < min_r), or on a
// line already, `heading` says so without a fit; a tail not on the slow
// manifold (r still changing by more than radial_band) is not fitted.
AngularDrift fitAngularDrift(const CrossSectionTrajectory& tr, const AngularDriftOptions& o = {});

// The radial part of the migration on a symmetry line (a capsule released on
// a diagonal or a face axis stays on it, so its migration is one-dimensional):
// near a stable radial equilibrium the linearised approach is one exponential,
// r(t) = r_eq + B exp(-(t - t0) / T), fitted by GSL nonlinear least squares
// over t >= t_from. It gives r_eq with a standard error from about one or two
// relaxation times T, long before a speed criterion could call the approach
// over (the rung's brackets, validation/duct_migration/README.md: T is
// hundreds of t_ad at Re_c = 10).
struct RadialApproachOptions {
  double t_from = 20;            // t_ad: after the release transient (the capsule's deformation)
  double line_tol = 0.02;        // w: every sample used must lie on the start's line within this
  double min_relaxations = 1.0;  // the fit's span (t_end - t_from) / T at least this for a decided r_eq
  // The model check: r_eq refitted over the span's last two thirds moves by
  // at most this (w) for a decided r_eq. Far from r_eq, or with a second,
  // slower mode, one exponential does not hold and the refit moves (the
  // a = 5 speed-accuracy run: 0.026w); a twentieth of the 0.02w within which
  // Fig. 4 calls an equilibrium on a line.
  double max_shift = 1e-3;
  void validate() const;         // throws std::invalid_argument naming the field
};

struct RadialApproach {
  bool fitted = false;    // the fit converged to a decaying approach (T > 0)
  bool decided = false;   // fitted over at least min_relaxations relaxation times, refit within max_shift
  std::string reason;     // why not fitted, or what it found
  EquilibriumType line = EquilibriumType::Other;  // the line the capsule moves on
  double r_eq = 0, r_eq_err = 0;  // w; r_eq_err: the fit's standard error
  double r_eq_shift = NAN;        // w: r_eq refitted over the last two thirds minus r_eq (NaN: refit failed)
  double B = 0;                   // w: r - r_eq at t_from (> 0: approached from outside)
  double T = 0, T_err = 0;        // t_ad: relaxation time
  double rms = 0;                 // w: residual RMS
  double t_from = 0, t_to = 0;    // t_ad: the fitted span
  double relaxations = 0;         // (t_to - t_from) / T
  int points = 0;
};

// Throws std::invalid_argument on series of unequal length, fewer than 3
// samples or time not increasing. Not fitted (with the reason) when a sample
// after t_from leaves the line, r does not approach monotonically (the three
// thirds of the span must step the same way, each by less), or the fit fails.
RadialApproach fitRadialApproach(const CrossSectionTrajectory& tr, const RadialApproachOptions& o = {});

}  // namespace softpair::analysis
