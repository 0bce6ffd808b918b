#include "perf/bandwidth.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace softpair::perf {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

void triad(double* a, const double* b, const double* c, double s, std::size_t n) {
#pragma omp parallel
  {
    // Contiguous static chunks, each a multiple of 8 doubles (64-byte lines).
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::size_t chunk = ((n / nt) / 8) * 8;
    const std::size_t begin = chunk * t, end = (t == nt - 1) ? n : begin + chunk;
    std::size_t i = begin;
#if defined(__AVX__)
    const __m256d vs = _mm256_set1_pd(s);
    for (; i + 4 <= end && (reinterpret_cast<std::uintptr_t>(a + i) % 32 != 0); ++i) a[i] = b[i] + s * c[i];
    for (; i + 4 <= end; i += 4) {
      const __m256d r = _mm256_add_pd(_mm256_loadu_pd(b + i), _mm256_mul_pd(vs, _mm256_loadu_pd(c + i)));
      _mm256_stream_pd(a + i, r);  // non-temporal: no read-for-ownership
    }
    _mm_sfence();
#endif
    for (; i < end; ++i) a[i] = b[i] + s * c[i];
  }
}

void updateInPlace(double* a, double s, double t, std::size_t n) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = s * a[i] + t;
}

TriadProbe::TriadProbe(std::size_t working_set_bytes)
    : n_(std::max<std::size_t>(working_set_bytes / (3 * sizeof(double)), 1 << 16)) {
  auto alloc = [this] {
    auto* p = static_cast<double*>(std::aligned_alloc(64, ((n_ * sizeof(double) + 63) / 64) * 64));
    if (!p) throw std::bad_alloc();
    return p;
  };
  a_ = alloc(); b_ = alloc(); c_ = alloc();
  // First touch with the same thread layout as the triad.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_; ++i) { a_[i] = 0; b_[i] = 1; c_[i] = 2; }
  triad(a_, b_, c_, 0.5, n_);  // warm-up
}

TriadProbe::~TriadProbe() { std::free(a_); std::free(b_); std::free(c_); }

double TriadProbe::measureGBs() {
  const auto t0 = std::chrono::steady_clock::now();
  triad(a_, b_, c_, 0.5, n_);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  volatile double sink = a_[n_ / 2];
  (void)sink;
  return double(bytes()) / s / 1e9;
}

double TriadProbe::measureUpdateGBs() {
  const auto t0 = std::chrono::steady_clock::now();
  // s < 1 and t > 0 keep the values bounded (no denormals however many passes).
  for (double* p : {a_, b_, c_}) updateInPlace(p, 0.999, 1e-3, n_);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  volatile double sink = a_[n_ / 2] + b_[n_ / 3] + c_[n_ / 4];
  (void)sink;
  return 2.0 * double(bytes()) / s / 1e9;
}

BandwidthResult triadBandwidth(std::size_t working_set_bytes, int repetitions) {
  TriadProbe probe(working_set_bytes);
  std::vector<double> gbs;
  for (int r = 0; r < std::max(repetitions, 1); ++r) gbs.push_back(probe.measureGBs());
  return {median(gbs), *std::max_element(gbs.begin(), gbs.end()), probe.bytes()};
}

}  // namespace softpair::perf
