#include "lattice/fluid.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace softpair::lattice {

using boundary::AxisKind;

const char* name(Precision p) { return p == Precision::FP64 ? "fp64" : "fp32"; }
const char* name(CollisionKind k) { return k == CollisionKind::BGK ? "bgk" : "trt"; }

Precision parsePrecision(const std::string& s) {
  if (s == "fp64") return Precision::FP64;
  if (s == "fp32") return Precision::FP32;
  throw std::invalid_argument("precision '" + s + "' is not one of fp64, fp32");
}

CollisionKind parseCollision(const std::string& s) {
  if (s == "bgk") return CollisionKind::BGK;
  if (s == "trt") return CollisionKind::TRT;
  throw std::invalid_argument("collision '" + s + "' is not one of bgk, trt");
}

void FluidParams::validate() const {
  if (!std::isfinite(tau) || tau <= 0.5)
    throw std::invalid_argument("tau = " + std::to_string(tau) + " must be > 1/2 (nu = (tau - 1/2)/3 > 0)");
  if (collision == CollisionKind::TRT && (!std::isfinite(trt_magic) || trt_magic <= 0))
    throw std::invalid_argument("TRT magic parameter must be > 0, got " + std::to_string(trt_magic));
  for (double f : body_force)
    if (!std::isfinite(f)) throw std::invalid_argument("body force is not finite");
}

namespace {

enum class ForceMode { None, Uniform, Field };

template <class S>
struct AlignedArray {
  S* data = nullptr;
  explicit AlignedArray(std::size_t n) {
    std::size_t bytes = ((n * sizeof(S) + 63) / 64) * 64;
    data = static_cast<S*>(std::aligned_alloc(64, bytes ? bytes : 64));
    if (!data) throw std::bad_alloc();
  }
  ~AlignedArray() { std::free(data); }
  AlignedArray(const AlignedArray&) = delete;
  AlignedArray& operator=(const AlignedArray&) = delete;
};

// A lattice link from a fluid node to a halo node. Periodic links copy between
// the halo slot and the slot of the periodic image; wall links bounce back
// half-way with the moving-wall term -2 w_j rho0 (c_j.u_w)/cs2 (Ladd 1994).
struct PeriodicLink {
  std::uint32_t halo, image;
  std::uint8_t dir;
};
template <class S>
struct WallLink {
  std::uint32_t halo, fluid;
  std::uint8_t dir;
  S correction;
};

template <class S>
class FluidT final : public Fluid {
 public:
  FluidT(const boundary::Box& b, const FluidParams& p)
      : Fluid(b, p),
        nx_(b.nodes[0]), ny_(b.nodes[1]), nz_(b.nodes[2]),
        sx_(nx_ + 2), sy_(ny_ + 2),
        n_((((nx_ + 2) * (ny_ + 2) * (nz_ + 2)) + 15) / 16 * 16),
        pops_(std::size_t(n_) * Q),
        force_(p.force_field ? std::size_t(n_) * 3 : 0) {
    for (int i = 0; i < Q; ++i) off_[i] = c[i][0] + sx_ * (c[i][1] + sy_ * c[i][2]);
    relax_.omega_plus = S(1.0 / p.tau);
    relax_.omega_minus = S(p.collision == CollisionKind::TRT ? trtOmegaMinus(p.tau, p.trt_magic) : 1.0 / p.tau);
    for (int a = 0; a < 3; ++a) body_[a] = S(p.body_force[a]);
    const bool uniform = body_[0] != S(0) || body_[1] != S(0) || body_[2] != S(0);
    mode_ = p.force_field ? ForceMode::Field : (uniform ? ForceMode::Uniform : ForceMode::None);
    // First touch with the kernels' static schedule (z slabs).
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_ + 2; ++z) {
      const long begin = z * sx_ * sy_, end = (z + 1) * sx_ * sy_;
      for (int i = 0; i < Q; ++i) std::memset(pops_.data + i * n_ + begin, 0, sizeof(S) * (end - begin));
      if (p.force_field)
        for (int a = 0; a < 3; ++a) std::memset(force_.data + a * n_ + begin, 0, sizeof(S) * (end - begin));
    }
    for (long i = (nz_ + 2) * sx_ * sy_; i < n_; ++i)
      for (int q = 0; q < Q; ++q) pops_.data[q * n_ + i] = S(0);
    buildLinks();
  }

  void step() override {
    const bool even = (time_ % 2) == 0;
    const bool trt = params_.collision == CollisionKind::TRT;
    switch (mode_) {
      case ForceMode::None: dispatch<ForceMode::None>(even, trt); break;
      case ForceMode::Uniform: dispatch<ForceMode::Uniform>(even, trt); break;
      case ForceMode::Field: dispatch<ForceMode::Field>(even, trt); break;
    }
    if (even) fillHaloAfterEven(); else returnHaloAfterOdd();
    ++time_;
  }

  void initialise(const InitialState& state) override {
    if (time_ % 2) throw std::logic_error("initialise() needs an even time step");
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z)
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          double rho = 1;
          Vec3 u{0, 0, 0};
          state(x, y, z, rho, u);
          const long n = index(x, y, z);
          for (int i = 0; i < Q; ++i)
            pops_.data[i * n_ + n] = S(equilibriumShifted<double>(i, rho, u[0], u[1], u[2]));
        }
  }

  double density(long x, long y, long z) const override {
    S g[Q];
    gather(index(x, y, z), g);
    double r = 1;
    for (int i = 0; i < Q; ++i) r += double(g[i]);
    return r;
  }

  Vec3 velocity(long x, long y, long z) const override {
    const long n = index(x, y, z);
    S g[Q];
    gather(n, g);
    const Vec3 f = forceAt(n);
    double rho = 1, j[3] = {0, 0, 0};
    for (int i = 0; i < Q; ++i) {
      rho += double(g[i]);
      for (int a = 0; a < 3; ++a) j[a] += c[i][a] * double(g[i]);
    }
    return {(j[0] + 0.5 * f[0]) / rho, (j[1] + 0.5 * f[1]) / rho, (j[2] + 0.5 * f[2]) / rho};
  }

  double totalMass() const override {
    std::vector<double> plane(nz_, 0.0);
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z) {
      double s = 0;
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          S g[Q];
          gather(index(x, y, z), g);
          double d = 1;
          for (int i = 0; i < Q; ++i) d += double(g[i]);
          s += d;
        }
      plane[z] = s;
    }
    double total = 0;
    for (double s : plane) total += s;  // fixed order: same bits for any thread count
    return total;
  }

  Vec3 wallMomentumExchange() const override {
    Vec3 m{0, 0, 0};
    if (time_ == 0) return m;
    const bool last_even = (time_ % 2) == 1;
    for (const auto& l : wall_) {
      const int j = l.dir;
      // Population that left the fluid towards the wall in the last step.
      const double out = last_even ? double(pops_.data[opposite(j) * n_ + l.fluid]) : double(pops_.data[j * n_ + l.halo]);
      const double transfer = 2 * out + 2 * w[j] + double(l.correction);  // f_out + f_back, unshifted
      for (int a = 0; a < 3; ++a) m[a] += c[j][a] * transfer;
    }
    return m;
  }

  void clearForceField() override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    std::memset(force_.data, 0, sizeof(S) * 3 * n_);
  }
  void addForce(long x, long y, long z, const Vec3& f) override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    const long n = index(x, y, z);
    for (int a = 0; a < 3; ++a) force_.data[a * n_ + n] += S(f[a]);
  }

  double bytesPerUpdate() const override {
    return double(sizeof(S)) * (2 * Q + (params_.force_field ? 3 : 0));
  }

 private:
  long index(long x, long y, long z) const { return (x + 1) + sx_ * ((y + 1) + sy_ * (z + 1)); }

  // The populations of node n at the current time: after an even step they
  // sit, swapped, in the upstream neighbours' slots.
  void gather(long n, S* g) const {
    if (time_ % 2 == 0)
      for (int i = 0; i < Q; ++i) g[i] = pops_.data[i * n_ + n];
    else
      for (int i = 0; i < Q; ++i) g[i] = pops_.data[opposite(i) * n_ + n - off_[i]];
  }

  Vec3 forceAt(long n) const {
    Vec3 f{double(body_[0]), double(body_[1]), double(body_[2])};
    if (params_.force_field)
      for (int a = 0; a < 3; ++a) f[a] += double(force_.data[a * n_ + n]);
    return f;
  }

  template <ForceMode FM>
  void dispatch(bool even, bool trt) {
    if (even) {
      if (trt) sweep<true, true, FM>(); else sweep<true, false, FM>();
    } else {
      if (trt) sweep<false, true, FM>(); else sweep<false, false, FM>();
    }
  }

  // The fused collide-and-stream sweep over all fluid nodes. Even: node n reads
  // slot i of itself and writes slot opposite(i) of itself. Odd: node n owns the
  // 19 slots (i, n + c_i); it reads the incoming population i from
  // (opposite(i), n - c_i) and writes the outgoing one to (i, n + c_i).
  template <bool Even, bool Trt, ForceMode FM>
  void sweep() {
    S* const base_ptr = pops_.data;
    const long n_stride = n_;
    const S* const fxp = force_.data;
    const S bx = body_[0], by = body_[1], bz = body_[2];
    const S om_p = relax_.omega_plus, om_m = relax_.omega_minus;
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z) {
      for (long y = 0; y < ny_; ++y) {
        const long row = index(0, y, z);
        S* q[Q];
        for (int i = 0; i < Q; ++i) q[i] = base_ptr + i * n_stride + row + (Even ? 0 : off_[i]);
        const S* fx = FM == ForceMode::Field ? fxp + row : nullptr;
        const S* fy = FM == ForceMode::Field ? fxp + n_stride + row : nullptr;
        const S* fz = FM == ForceMode::Field ? fxp + 2 * n_stride + row : nullptr;
#pragma GCC ivdep
        for (long x = 0; x < nx_; ++x) {
          S g[Q];
#pragma GCC unroll 19
          for (int i = 0; i < Q; ++i) g[i] = Even ? q[i][x] : q[opposite(i)][x];
          S Fx = 0, Fy = 0, Fz = 0;
          if constexpr (FM != ForceMode::None) { Fx = bx; Fy = by; Fz = bz; }
          if constexpr (FM == ForceMode::Field) { Fx += fx[x]; Fy += fy[x]; Fz += fz[x]; }
          if constexpr (Trt) collideTRT(g, Fx, Fy, Fz, om_p, om_m);
          else collideBGK(g, Fx, Fy, Fz, om_p);
#pragma GCC unroll 19
          for (int i = 0; i < Q; ++i) {
            if constexpr (Even) q[opposite(i)][x] = g[i];
            else q[i][x] = g[i];
          }
        }
      }
    }
  }

  void buildLinks() {
    const long n3[3] = {nx_, ny_, nz_};
    for (long z = 0; z < nz_; ++z)
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          if (x > 0 && x < nx_ - 1 && y > 0 && y < ny_ - 1 && z > 0 && z < nz_ - 1) continue;
          const long p[3] = {x, y, z};
          for (int j = 1; j < Q; ++j) {
            long h[3];
            bool outside = false, wall = false;
            Vec3 uw{0, 0, 0};
            int crossed_walls = 0;
            for (int a = 0; a < 3; ++a) {
              h[a] = p[a] + c[j][a];
              if (h[a] >= 0 && h[a] < n3[a]) continue;
              outside = true;
              if (box_.axes[a].kind == AxisKind::Walls) {
                wall = true;
                const auto& v = h[a] < 0 ? box_.axes[a].low_wall_velocity : box_.axes[a].high_wall_velocity;
                for (int b = 0; b < 3; ++b) uw[b] += v[b];
                ++crossed_walls;
              }
            }
            if (!outside) continue;
            const auto halo = std::uint32_t(index(h[0], h[1], h[2]));
            if (wall) {
              // A link through an edge crosses two walls: use their mean velocity.
              double cu = 0;
              for (int b = 0; b < 3; ++b) cu += c[j][b] * uw[b] / crossed_walls;
              wall_.push_back({halo, std::uint32_t(index(x, y, z)), std::uint8_t(j), S(-2.0 * w[j] * cu / cs2)});
            } else {
              long im[3];
              for (int a = 0; a < 3; ++a) im[a] = (h[a] + n3[a]) % n3[a];
              periodic_.push_back({halo, std::uint32_t(index(im[0], im[1], im[2])), std::uint8_t(j)});
            }
          }
        }
  }

  // After an even step the outgoing populations sit in their node's swapped
  // slots; put into each halo slot the population that the odd step will read.
  void fillHaloAfterEven() {
    S* p = pops_.data;
    const long ns = n_;
    const long np = long(periodic_.size()), nw = long(wall_.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < np; ++k) {
      const auto& l = periodic_[k];
      p[l.dir * ns + l.halo] = p[l.dir * ns + l.image];
    }
#pragma omp parallel for schedule(static)
    for (long k = 0; k < nw; ++k) {
      const auto& l = wall_[k];
      p[l.dir * ns + l.halo] = p[opposite(l.dir) * ns + l.fluid] + l.correction;
    }
  }

  // After an odd step the halo holds what streamed out of the box; hand it to
  // the periodic image or bounce it back into the node it came from.
  void returnHaloAfterOdd() {
    S* p = pops_.data;
    const long ns = n_;
    const long np = long(periodic_.size()), nw = long(wall_.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < np; ++k) {
      const auto& l = periodic_[k];
      p[l.dir * ns + l.image] = p[l.dir * ns + l.halo];
    }
#pragma omp parallel for schedule(static)
    for (long k = 0; k < nw; ++k) {
      const auto& l = wall_[k];
      p[opposite(l.dir) * ns + l.fluid] = p[l.dir * ns + l.halo] + l.correction;
    }
  }

  const long nx_, ny_, nz_, sx_, sy_, n_;
  long off_[Q];
  AlignedArray<S> pops_;
  AlignedArray<S> force_;
  Relaxation<S> relax_{};
  S body_[3];
  ForceMode mode_;
  std::vector<PeriodicLink> periodic_;
  std::vector<WallLink<S>> wall_;
};

}  // namespace

std::unique_ptr<Fluid> Fluid::create(const boundary::Box& box, const FluidParams& params) {
  box.validate();
  params.validate();
  if (params.precision == Precision::FP64) return std::make_unique<FluidT<double>>(box, params);
  return std::make_unique<FluidT<float>>(box, params);
}

}  // namespace softpair::lattice
