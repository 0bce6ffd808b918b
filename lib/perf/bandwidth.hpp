#pragma once
// The machine's streaming memory bandwidth, measured the way the fluid kernel
// uses memory: a STREAM-style triad a = b + s c with non-temporal stores (so no
// write-allocate traffic: 24 bytes moved per element), on a working set as
// large as the lattice populations, with the benchmark's thread count.
#include <cstddef>
#include <vector>

namespace softpair::perf {

struct BandwidthResult {
  double median_gbs;  // 1e9 bytes per second
  double best_gbs;
  std::size_t working_set_bytes;
};

BandwidthResult triadBandwidth(std::size_t working_set_bytes, int repetitions);

// Triad arrays kept alive so that a benchmark can interleave bandwidth probes
// with kernel timings (the machine's bandwidth drifts on shared hosts).
class TriadProbe {
 public:
  explicit TriadProbe(std::size_t working_set_bytes);
  ~TriadProbe();
  TriadProbe(const TriadProbe&) = delete;
  TriadProbe& operator=(const TriadProbe&) = delete;
  double measureGBs();  // one timed triad pass
  // One timed in-place update pass over the same arrays, x = s x + t: each line
  // is read and written back (16 B per element, no write-allocate since the
  // load brings the line in), the access pattern of the in-place AA kernel.
  double measureUpdateGBs();
  std::size_t bytes() const { return 3 * n_ * sizeof(double); }

 private:
  std::size_t n_;
  double *a_, *b_, *c_;
};

// Pure helper for the triad, exposed for tests: a[i] = b[i] + s * c[i].
void triad(double* a, const double* b, const double* c, double s, std::size_t n);
// In-place update a[i] = s * a[i] + t (ordinary stores), exposed for tests.
void updateInPlace(double* a, double s, double t, std::size_t n);

double median(std::vector<double> v);

}  // namespace softpair::perf
