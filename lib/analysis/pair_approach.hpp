#pragma once
// The slow approach of a capsule pair beyond the interaction range (Fig. 7's
// La = 10 map, session 28): two soft capsules on the centreline close in at a
// speed that falls exponentially with their distance, the slow first phase of
// pair formation of the paper's §4.4. Pure functions on |dx|(t) series:
// the windows' speeds, the law fitted to them, and the time it predicts for a
// pair to come within reach.
#include <vector>

namespace softpair::analysis {

struct ApproachOptions {
  // Windows between t_from and t_to (t_ad). t_to is the map's common bound
  // (1000 t_ad), so that a run lengthened past it is predicted by the law,
  // not fitted by it; t_from leaves out the release transient.
  double t_from = 500, t_to = 1000;
  double window = 100;   // t_ad per window
  double ref_a = 5;      // the law's reference distance (the interaction range 2h at chi = 0.4)
  double target_a = 4.5; // the distance whose crossing is predicted: inside the range
};

// One window [t_a, t_b] of a pair whose |dx| fell over it, beyond the range.
struct ApproachWindow {
  double t_a = 0, t_b = 0;
  double dx_mid_a = 0;  // mean of |dx| at the two ends (a)
  double speed = 0;     // (|dx|(t_a) - |dx|(t_b)) / (t_b - t_a), a per t_ad, > 0
};

// The windows of one series (t in t_ad, increasing; |dx| in a), |dx| taken
// at the window ends by linear interpolation: [t_from + j window, t_from +
// (j+1) window] up to t_to, those with |dx| beyond `range_a` at both ends
// and falling. Empty when the series ends before a window's end.
std::vector<ApproachWindow> approachWindows(const std::vector<double>& t, const std::vector<double>& dx_abs_a,
                                            double range_a, const ApproachOptions& opt);

// Whether a run counts towards the law: it ran at least to t_from + window,
// and |dx| stays beyond the range over the last_window before its end or t_to,
// whichever comes first: apart at the map's bound, closing in, slowly
// separating or frozen apart (settled there: its stop rule ended it early).
// A capture is within reach there. The caller leaves out the scatters that
// reached the scatter distance (moving apart, not closing).
bool apartAtBound(const std::vector<double>& t, const std::vector<double>& dx_abs_a, double range_a,
                  double last_window, const ApproachOptions& opt);

// y at time t: analysis/curve.hpp's interpolate, t clamped to the series' ends.
double valueAt(const std::vector<double>& t, const std::vector<double>& y, double at);

// v(|dx|) = v_ref exp(-k (|dx|/a - ref_a)), fitted as a line in ln v
// (least squares, analysis/fit.hpp); rms_ln is the rms residual in ln v.
struct ApproachLaw {
  double v_ref = 0, k = 0, ref_a = 5, rms_ln = 0;
  int windows = 0;
  bool fitted = false;  // at least 3 windows
};
ApproachLaw fitApproachLaw(const std::vector<ApproachWindow>& w, double ref_a);

// The time the law takes from |dx| = from_a to to_a < from_a:
// the integral of d|dx| / v(|dx|) = (e^{k(from - ref)} - e^{k(to - ref)}) / (k v_ref).
// 0 when from_a <= to_a.
double approachTime(const ApproachLaw& law, double from_a, double to_a);

// The first time after t_after at which |dx| <= target_a; -1 if none.
double firstCrossing(const std::vector<double>& t, const std::vector<double>& dx_abs_a, double target_a, double t_after);

}  // namespace softpair::analysis
