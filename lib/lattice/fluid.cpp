#include "lattice/fluid.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace softpair::lattice {

using boundary::FaceKind;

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

// A lattice link from a fluid node to a halo node, as two element offsets into
// the population array: it bounces back half-way with the moving-wall term
// -2 w_j rho0 (c_j.u_w)/cs2 (Ladd 1994). (Periodic links need no list: see
// neighbourRows and blockStep.)
template <class S>
struct WallLink {
  std::uint32_t halo, fluid;  // slot dir at the halo node, slot opposite(dir) at the fluid node
  std::uint8_t dir;
  S correction;
};

// Layout (AoSoA): each row of constant (y, z) is a sequence of blocks of L
// consecutive x positions, L = 64 bytes / sizeof(S); a block holds the 19
// directions one after another, L values (one cache line) each. A block is thus
// one contiguous 19-line stream, which is what lets the in-place sweep run at
// the streaming bandwidth (a separate array per direction gives 19 concurrent
// streams and stalls well below it). Row padding: block 0 holds the left x
// halo in its last lane, fluid x = 0 starts block 1, and one spare block after
// the last fluid block holds the right halo. Rows and planes are not padded:
// padding against 4 KiB address aliasing helped the masked stores of the
// session-4 odd sweep and slows the present one (data/bench/README.md).
template <class S>
class FluidT final : public Fluid {
  static constexpr int L = 64 / sizeof(S);
  static constexpr int kPrefetchBlocks = 8;  // blocks ahead (~10 KB)
  static constexpr std::size_t kBoxPrefetchBlocks = 4;  // velocityBox: listed blocks ahead
  static constexpr long kAddPrefetchRows = 2;            // addForceBox: rows ahead
  typedef S V __attribute__((vector_size(64)));
  using M = std::conditional_t<sizeof(S) == 8, std::int64_t, std::int32_t>;
  typedef M VM __attribute__((vector_size(64)));

 public:
  FluidT(const boundary::Box& b, const FluidParams& p)
      : Fluid(b, p),
        nx_(b.nodes[0]), ny_(b.nodes[1]), nz_(b.nodes[2]),
        fluid_blocks_((nx_ + L - 1) / L),
        blocks_per_row_(fluid_blocks_ + 2),
        row_(blocks_per_row_ * Q * L),
        plane_(row_ * (ny_ + 2)),
        frow_(blocks_per_row_ * 3 * L),
        fplane_(frow_ * (ny_ + 2)),
        pops_(checkedSize(plane_ * (nz_ + 2))),
        force_(p.force_field ? std::size_t(fplane_ * (nz_ + 2)) : 0) {
    omega_p_ = S(1.0 / p.tau);
    omega_m_ = S(p.collision == CollisionKind::TRT ? trtOmegaMinus(p.tau, p.trt_magic) : 1.0 / p.tau);
    for (int a = 0; a < 3; ++a) body_[a] = S(p.body_force[a]);
    const bool uniform = body_[0] != S(0) || body_[1] != S(0) || body_[2] != S(0);
    mode_ = p.force_field ? ForceMode::Field : (uniform ? ForceMode::Uniform : ForceMode::None);
    const int rem = int(nx_ - (fluid_blocks_ - 1) * L);  // fluid lanes in the last block
    for (int l = 0; l < L; ++l) last_mask_[l] = l < rem ? M(-1) : M(0);
    last_partial_ = rem < L;
    wrap_x_ = b.periodic(0) && rem == L;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) interior_off_[rowIndex(dy, dz)] = dy * row_ + dz * plane_;
    // First touch with the kernels' static schedule (z slabs).
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_ + 2; ++z) {
      std::memset(pops_.data + z * plane_, 0, sizeof(S) * plane_);
      if (p.force_field) std::memset(force_.data + z * fplane_, 0, sizeof(S) * fplane_);
    }
    buildLinks();
    buildFaceLines();
  }

  void step() override {
    const bool even = (time_ % 2) == 0;
    const bool trt = params_.collision == CollisionKind::TRT;
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    switch (mode_) {
      case ForceMode::None: dispatch<ForceMode::None>(even, trt); break;
      case ForceMode::Uniform: dispatch<ForceMode::Uniform>(even, trt); break;
      case ForceMode::Field: dispatch<ForceMode::Field>(even, trt); break;
    }
    const auto t1 = Clock::now();
    if (even) fillHaloAfterEven(); else returnHaloAfterOdd();
    const auto t2 = Clock::now();
    (even ? phase_seconds_.even_sweep : phase_seconds_.odd_sweep) += std::chrono::duration<double>(t1 - t0).count();
    phase_seconds_.halo += std::chrono::duration<double>(t2 - t1).count();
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
          for (int i = 0; i < Q; ++i)
            pops_.data[slot(i, x, y, z)] = S(equilibriumShifted<double>(i, rho, u[0], u[1], u[2]));
        }
  }

  double density(long x, long y, long z) const override {
    S g[Q];
    gather(x, y, z, g);
    double r = 1;
    for (int i = 0; i < Q; ++i) r += double(g[i]);
    return r;
  }

  Vec3 velocity(long x, long y, long z) const override {
    S g[Q];
    gather(x, y, z, g);
    const Vec3 f = forceAt(x, y, z);
    double rho = 1, j[3] = {0, 0, 0};
    for (int i = 0; i < Q; ++i) {
      rho += double(g[i]);
      for (int a = 0; a < 3; ++a) j[a] += c[i][a] * double(g[i]);
    }
    return {(j[0] + 0.5 * f[0]) / rho, (j[1] + 0.5 * f[1]) / rho, (j[2] + 0.5 * f[2]) / rho};
  }

  void velocityBox(const std::array<long, 3>& lo, const std::array<long, 3>& size, std::vector<Vec3>& out,
                   const std::vector<char>* needed) const override {
    checkBox(lo, size);
    out.resize(std::size_t(size[0] * size[1] * size[2]));
    if (needed && needed->size() != out.size()) throw std::invalid_argument("velocityBox: mask size mismatch");
    const bool odd = time_ % 2 == 1;
    // The box's nodes lie in lines the last sweep left in memory, a few blocks
    // per row (a membrane shell crosses a row in short runs): latency-bound.
    // So a plane's needed blocks are listed first and each block's lines are
    // prefetched a few blocks ahead of its velocity (data/bench/README.md,
    // session 6).
    struct Item {
      long j, y, b;  // box row, its lattice row, lattice block
      int i0, i1;    // box x range [i0, i1) that lies in block b
    };
#pragma omp parallel for schedule(static)
    for (long k = 0; k < size[2]; ++k) {
      const long z = wrap(lo[2] + k, 2);
      std::vector<Item> items;
      for (long j = 0; j < size[1]; ++j) {
        const std::size_t row_out = std::size_t((k * size[1] + j) * size[0]);
        for (long i = 0; i < size[0]; ++i) {
          if (needed && !(*needed)[row_out + i]) continue;
          const long b = (wrap(lo[0] + i, 0) + L) / L;
          if (!items.empty() && items.back().j == j && items.back().b == b) items.back().i1 = int(i + 1);
          else items.push_back({j, wrap(lo[1] + j, 1), b, int(i), int(i + 1)});
        }
      }
      alignas(64) S ux[L], uy[L], uz[L];
      for (std::size_t n = 0; n < items.size(); ++n) {
        if (n + kBoxPrefetchBlocks < items.size()) {
          const Item& a = items[n + kBoxPrefetchBlocks];
          if (odd) prefetchBlockVelocity<true>(a.y, z, a.b);
          else prefetchBlockVelocity<false>(a.y, z, a.b);
        }
        const Item& it = items[n];
        if (odd) blockVelocity<true>(it.y, z, it.b, ux, uy, uz);
        else blockVelocity<false>(it.y, z, it.b, ux, uy, uz);
        const std::size_t row_out = std::size_t((k * size[1] + it.j) * size[0]);
        for (long i = it.i0; i < it.i1; ++i) {
          if (needed && !(*needed)[row_out + i]) continue;
          const long lane = (wrap(lo[0] + i, 0) + L) % L;
          out[row_out + i] = {double(ux[lane]), double(uy[lane]), double(uz[lane])};
        }
      }
    }
  }

  // The lines blockVelocity<AfterEven>(y, z, b) will read (a prefetch hint:
  // a row end's wrapped neighbour block is not followed, harmless).
  template <bool AfterEven>
  void prefetchBlockVelocity(long y, long z, long b) const {
    const S* const blk = pops_.data + rowBase(y, z) + b * (Q * L);
    if constexpr (!AfterEven) {
      for (int i = 0; i < Q; ++i) __builtin_prefetch(blk + i * L, 0, 3);
    } else {
      long boundary_off[9];
      const long* const off = rowOffsets(y, z, boundary_off);
      for (int i = 0; i < Q; ++i) {
        const S* p = blk + off[rowIndex(-c[i][1], -c[i][2])] + opposite(i) * L;
        __builtin_prefetch(p, 0, 3);
        if (c[i][0] != 0) __builtin_prefetch(p + (c[i][0] < 0 ? Q * L : -Q * L), 0, 3);
      }
    }
    if (params_.force_field) {
      const S* fb = force_.data + (z + 1) * fplane_ + (y + 1) * frow_ + b * (3 * L);
      for (int a = 0; a < 3; ++a) __builtin_prefetch(fb + a * L, 0, 3);
    }
  }

  // Velocity u = (sum g c + F/2)/rho of the L nodes of block b in row (y, z),
  // in the storage precision as in the sweep. AfterEven: the populations sit,
  // swapped, in the upstream neighbours' slots (read as the odd sweep reads).
  template <bool AfterEven>
  void blockVelocity(long y, long z, long b, S* ux, S* uy, S* uz) const {
    const S* const blk = pops_.data + rowBase(y, z) + b * (Q * L);
    long boundary_off[9];
    const long* const off = rowOffsets(y, z, boundary_off);
    const long prev = blockStep(b, -1), next = blockStep(b, +1);
    V g[Q];
    auto read = [&]<int I>() SOFTPAIR_INLINE_LAMBDA {
      if constexpr (!AfterEven) g[I] = load(blk + I * L);
      else g[I] = loadShifted<-c[I][0]>(blk + off[rowIndex(-c[I][1], -c[I][2])] + opposite(I) * L,
                                          c[I][0] < 0 ? next : prev);
    };
    [&]<int... I>(std::integer_sequence<int, I...>) SOFTPAIR_INLINE_LAMBDA { (read.template operator()<I>(), ...); }(
        std::make_integer_sequence<int, Q>{});
    V Fx{}, Fy{}, Fz{};
    Fx += body_[0];
    Fy += body_[1];
    Fz += body_[2];
    if (params_.force_field) {
      const S* fb = force_.data + (z + 1) * fplane_ + (y + 1) * frow_ + b * (3 * L);
      Fx += load(fb);
      Fy += load(fb + L);
      Fz += load(fb + 2 * L);
    }
    const auto m = moments(g, Fx, Fy, Fz);  // Moments<V> (spelt out, the typedef would lose its vector attribute)
    store(ux, m.ux);
    store(uy, m.uy);
    store(uz, m.uz);
  }

  void clearForceBox(const std::array<long, 3>& lo, const std::array<long, 3>& size) override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    checkBox(lo, size);
    const bool inside_x = lo[0] >= 0 && lo[0] + size[0] <= nx_;
#pragma omp parallel for schedule(static) if (injective(size))
    for (long k = 0; k < size[2]; ++k)
      for (long j = 0; j < size[1]; ++j) {
        const long y = wrap(lo[1] + j, 1), z = wrap(lo[2] + k, 2);
        if (inside_x && size[0] > 0) {  // whole blocks of the row: lanes outside the box are zeroed too, which
                                        // is harmless, every force of the last step is being cleared
          const long b0 = (lo[0] + L) / L, b1 = (lo[0] + size[0] - 1 + L) / L;
          std::memset(force_.data + (z + 1) * fplane_ + (y + 1) * frow_ + b0 * (3 * L), 0,
                      sizeof(S) * std::size_t((b1 - b0 + 1) * 3 * L));
          continue;
        }
        for (long i = 0; i < size[0]; ++i) {
          const long x = wrap(lo[0] + i, 0);
          for (int a = 0; a < 3; ++a) force_.data[forceSlot(a, x, y, z)] = S(0);
        }
      }
  }

  void addForceBox(const std::array<long, 3>& lo, const std::array<long, 3>& size,
                   const std::vector<Vec3>& force) override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    checkBox(lo, size);
    if (force.size() != std::size_t(size[0] * size[1] * size[2])) throw std::invalid_argument("addForceBox: size mismatch");
    // On a periodic axis a box wider than the domain maps two box nodes onto
    // one lattice node, and the order of those adds must not depend on
    // threads: such boxes are added serially, others by planes in parallel
    // (every lattice node then gets at most one add: the same bits).
    // A membrane shell crosses each row in short runs whose field lines the
    // fluid step has evicted: the lines of the row kAddPrefetchRows ahead are
    // requested (for writing) while this one is added, so the misses overlap.
    const bool inside_x = lo[0] >= 0 && lo[0] + size[0] <= nx_;
    const long b0 = (lo[0] + L) / L, b1 = (lo[0] + size[0] - 1 + L) / L;
#pragma omp parallel for schedule(static) if (injective(size))
    for (long k = 0; k < size[2]; ++k)
      for (long j = 0; j < size[1]; ++j) {
        const long y = wrap(lo[1] + j, 1), z = wrap(lo[2] + k, 2);
        S* const frow = force_.data + (z + 1) * fplane_ + (y + 1) * frow_;  // forceSlot's row
        const Vec3* const f = force.data() + (k * size[1] + j) * size[0];
        if (inside_x && size[0] > 0 && j + kAddPrefetchRows < size[1]) {
          const S* ahead = force_.data + (z + 1) * fplane_ + (wrap(lo[1] + j + kAddPrefetchRows, 1) + 1) * frow_;
          for (long b = b0; b <= b1; ++b)
            for (int a = 0; a < 3; ++a) __builtin_prefetch(ahead + b * (3 * L) + a * L, 1, 3);
        }
        // x steps along the row; it wraps only on a periodic x (checkBox keeps
        // a wall axis' box inside the fluid).
        for (long i = 0, x = wrap(lo[0], 0); i < size[0]; ++i, x = x + 1 == nx_ ? 0 : x + 1) {
          if (f[i][0] == 0 && f[i][1] == 0 && f[i][2] == 0) continue;
          const long px = x + L;
          S* const p = frow + (px / L) * (3 * L) + px % L;
          for (int a = 0; a < 3; ++a) p[a * L] += S(f[i][a]);
        }
      }
  }

  Summary summary() const override {
    std::vector<double> plane(nz_, 0.0), fastest(nz_, 0.0);
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z) {
      double s = 0, m = 0;
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          S g[Q];
          gather(x, y, z, g);
          double d = 1, j[3] = {0, 0, 0};
          for (int i = 0; i < Q; ++i) {
            d += double(g[i]);
            for (int a = 0; a < 3; ++a) j[a] += c[i][a] * double(g[i]);
          }
          s += d;
          const double u2 = (j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / (d * d);
          m = (u2 > m || u2 != u2) ? u2 : m;  // NaN wins, so a blow-up is seen
        }
      plane[z] = s;
      fastest[z] = m;
    }
    Summary r;
    for (long z = 0; z < nz_; ++z) {
      r.mass += plane[z];
      if (fastest[z] > r.max_speed || fastest[z] != fastest[z]) r.max_speed = fastest[z];
    }
    r.max_speed = std::sqrt(r.max_speed);
    return r;
  }

  double totalMass() const override {
    std::vector<double> plane(nz_, 0.0);
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z) {
      double s = 0;
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          S g[Q];
          gather(x, y, z, g);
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
      const double out = double(pops_.data[last_even ? l.fluid : l.halo]);
      const double transfer = 2 * out + 2 * w[j] + double(l.correction);  // f_out + f_back, unshifted
      for (int a = 0; a < 3; ++a) m[a] += c[j][a] * transfer;
    }
    return m;
  }

  void clearForceField() override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    std::memset(force_.data, 0, sizeof(S) * fplane_ * (nz_ + 2));
  }
  void addForce(long x, long y, long z, const Vec3& f) override {
    if (!params_.force_field) throw std::logic_error("fluid has no force field");
    for (int a = 0; a < 3; ++a) force_.data[forceSlot(a, x, y, z)] += S(f[a]);
  }

  std::size_t stateBytes() const override { return sizeof(S) * std::size_t(plane_ * (nz_ + 2)); }
  void writeState(std::ostream& out) const override {
    const std::int64_t t = time_;
    out.write(reinterpret_cast<const char*>(&t), sizeof t);
    out.write(reinterpret_cast<const char*>(pops_.data), std::streamsize(stateBytes()));
    if (!out) throw std::runtime_error("cannot write the fluid state");
  }
  void readState(std::istream& in) override {
    std::int64_t t = 0;
    in.read(reinterpret_cast<char*>(&t), sizeof t);
    in.read(reinterpret_cast<char*>(pops_.data), std::streamsize(stateBytes()));
    if (!in || t < 0) throw std::runtime_error("fluid state is truncated or does not match this box and precision");
    time_ = t;
  }

  double bytesPerUpdate() const override {
    return double(sizeof(S)) * (2 * Q + (params_.force_field ? 3 : 0));
  }

 private:
  long wrap(long i, int axis) const {
    if (!box_.periodic(axis)) return i;
    const long n = box_.nodes[axis];
    if (i >= 0 && i < n) return i;  // the common case, no division
    if (i < 0 && i >= -n) return i + n;
    if (i >= n && i < 2 * n) return i - n;
    return ((i % n) + n) % n;
  }
  // A node box no wider than the domain on any axis maps onto distinct nodes.
  bool injective(const std::array<long, 3>& size) const {
    return size[0] <= nx_ && size[1] <= ny_ && size[2] <= nz_;
  }
  void checkBox(const std::array<long, 3>& lo, const std::array<long, 3>& size) const {
    for (int a = 0; a < 3; ++a) {
      if (size[a] < 0) throw std::invalid_argument("node box with negative size");
      if (!box_.periodic(a) && (lo[a] < 0 || lo[a] + size[a] > box_.nodes[a]))
        throw std::invalid_argument(std::string("node box leaves the fluid across the faces of axis ") +
                                    boundary::axisName(a));
    }
  }

  static std::size_t checkedSize(long n) {
    if (double(n) >= 4.0e9) throw std::invalid_argument("box too large: population array exceeds 2^32 elements");
    return std::size_t(n);
  }
  long rowBase(long y, long z) const { return (z + 1) * plane_ + (y + 1) * row_; }
  // Axes the sweep addresses directly across their faces: periodic y and z,
  // and periodic x when its rows hold whole blocks (then x + 1 past the last
  // block is lane 0 of the first). An unwrapped periodic x uses the x halo.
  bool wraps(int axis) const { return axis == 0 ? wrap_x_ : box_.periodic(axis); }
  long wrapped(long i, int axis) const { return wraps(axis) ? wrap(i, axis) : i; }
  static constexpr int rowIndex(int dy, int dz) { return (dy + 1) * 3 + (dz + 1); }
  // Element offsets from row (y, z) to rows (y + dy, z + dz), dy, dz in
  // {-1, 0, 1}, at off[rowIndex(dy, dz)]: the opposite face's row on periodic
  // axes, the halo row on wall axes.
  void neighbourRows(long y, long z, long* off) const {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        off[rowIndex(dy, dz)] = rowBase(wrapped(y + dy, 1), wrapped(z + dz, 2)) - rowBase(y, z);
  }
  // neighbourRows for row (y, z): the shared table of interior rows unless the
  // row lies on a wrapped face (then computed into `scratch`).
  const long* rowOffsets(long y, long z, long* scratch) const {
    if ((wraps(1) && (y == 0 || y == ny_ - 1)) || (wraps(2) && (z == 0 || z == nz_ - 1))) {
      neighbourRows(y, z, scratch);
      return scratch;
    }
    return interior_off_;
  }
  // Offset from fluid block b to its neighbour b + s (s = ±1) in the same row.
  long blockStep(long b, int s) const {
    if (wrap_x_ && s < 0 && b == 1) return (fluid_blocks_ - 1) * (Q * L);
    if (wrap_x_ && s > 0 && b == fluid_blocks_) return -(fluid_blocks_ - 1) * (Q * L);
    return s * (Q * L);
  }
  // Element offset of population i at node (x, y, z); x in [-1, nx], y, z in [-1, n].
  long slot(int i, long x, long y, long z) const {
    const long px = x + L;
    return rowBase(y, z) + (px / L) * (Q * L) + i * L + px % L;
  }
  long forceSlot(int a, long x, long y, long z) const {
    const long px = x + L;
    return (z + 1) * fplane_ + (y + 1) * frow_ + (px / L) * (3 * L) + a * L + px % L;
  }

  // The populations of node (x, y, z) at the current time: after an even step
  // they sit, swapped, in the upstream neighbours' slots.
  void gather(long x, long y, long z, S* g) const {
    if (time_ % 2 == 0)
      for (int i = 0; i < Q; ++i) g[i] = pops_.data[slot(i, x, y, z)];
    else
      for (int i = 0; i < Q; ++i)
        g[i] = pops_.data[slot(opposite(i), wrapped(x - c[i][0], 0), wrapped(y - c[i][1], 1), wrapped(z - c[i][2], 2))];
  }

  Vec3 forceAt(long x, long y, long z) const {
    Vec3 f{double(body_[0]), double(body_[1]), double(body_[2])};
    if (params_.force_field)
      for (int a = 0; a < 3; ++a) f[a] += double(force_.data[forceSlot(a, x, y, z)]);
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

  static SOFTPAIR_INLINE V load(const S* p) { return *reinterpret_cast<const V*>(p); }
  static SOFTPAIR_INLINE void store(S* p, V v) { *reinterpret_cast<V*>(p) = v; }

  // The L values at x positions (block lanes) + s, s in {-1, 0, 1}; p points at
  // one direction's line in the block, neighbouring blocks are QL away.
  // `step` is the offset to the neighbouring block in the direction of Sh
  // (±QL, or the row's other end when x wraps: blockStep).
  template <int Sh>
  static SOFTPAIR_INLINE V loadShifted(const S* p, long step = Sh * Q * L) {
    if constexpr (Sh == 0) return load(p);
    else if constexpr (Sh > 0) return __builtin_shuffle(load(p), load(p + step), shiftUp());
    else return __builtin_shuffle(load(p + step), load(p), shiftDown());
  }
  // Writes v to x positions (block lanes) + s; the two touched lines are
  // read-modified-written, which is safe because in the odd sweep every slot
  // has exactly one owner and a row's blocks are visited in order by one thread.
  // (The sweep uses it for a partial last block only.)
  template <int Sh>
  static SOFTPAIR_INLINE void storeShifted(S* p, V v, long step = Sh * Q * L) {
    if constexpr (Sh == 0) store(p, v);
    else if constexpr (Sh > 0) {
      // lanes 1..L-1 of this block <- v[0..L-2]; lane 0 of the next <- v[L-1]
      store(p, __builtin_shuffle(load(p), v, keepFirstThenShifted()));
      store(p + step, __builtin_shuffle(load(p + step), v, lastIntoFirst()));
    } else {
      // lanes 0..L-2 of this block <- v[1..L-1]; lane L-1 of the previous <- v[0]
      store(p, __builtin_shuffle(load(p), v, shiftedThenKeepLast()));
      store(p + step, __builtin_shuffle(load(p + step), v, firstIntoLast()));
    }
  }
  static constexpr VM makeMask(int kind) {
    VM m{};
    for (int l = 0; l < L; ++l) {
      switch (kind) {
        case 0: m[l] = l + 1; break;                          // [a b] -> a[1..], b[0]
        case 1: m[l] = L - 1 + l; break;                      // [a b] -> a[L-1], b[0..L-2]
        case 2: m[l] = l == 0 ? 0 : L + l - 1; break;         // old[0], v[0..L-2]
        case 3: m[l] = l == 0 ? L + L - 1 : l; break;         // v[L-1], old[1..]
        case 4: m[l] = l == L - 1 ? L - 1 : L + l + 1; break; // v[1..], old[L-1]
        default: m[l] = l == L - 1 ? L : l; break;            // old[0..L-2], v[0]
      }
    }
    return m;
  }
  static constexpr VM shiftUp() { return makeMask(0); }
  static constexpr VM shiftDown() { return makeMask(1); }
  static constexpr VM keepFirstThenShifted() { return makeMask(2); }
  static constexpr VM lastIntoFirst() { return makeMask(3); }
  static constexpr VM shiftedThenKeepLast() { return makeMask(4); }
  static constexpr VM firstIntoLast() { return makeMask(5); }

  // The fused collide-and-stream sweep over all fluid nodes, a block of L
  // nodes at a time. Even: a node reads slot i of itself and writes slot
  // opposite(i) of itself. Odd: a node owns the 19 slots (i, x + c_i); it reads
  // the incoming population i from (opposite(i), x - c_i) and writes the
  // outgoing one to (i, x + c_i). Lanes past nx in a partial last block keep
  // the old contents of every slot they would write. Periodic axes are
  // addressed directly (neighbourRows, blockStep): a node at a periodic face
  // reads and writes the slots at the opposite face, so those axes need no
  // halo pass. Each slot still has exactly one owner, and the owners of a
  // cache line all lie in one row (one thread), so there are no races.
  // The odd sweep writes whole aligned lines: the line of an x-shifted slot
  // takes L - 1 lanes from one block and one lane from its neighbour, so it
  // is stored once both are known (out[]: x + 1 in block b, x - 1 in block
  // b + 1). No load then touches a line with a store in flight, and no
  // masked store is needed. Against the session-4 sweep (one rotation and two
  // masked stores per shifted slot) this and the regrouped collision
  // (collision.hpp) raised the 2-thread roofline fraction at 128^3 FP64 from
  // 0.51-0.78 to 0.9-1.0 (data/bench/README.md, session 5). Each pair is stored
  // as soon as it is collided (collideThen): fewer live registers, fewer spills.
  template <bool Even, bool Trt, ForceMode FM>
  void sweep() {
    S* const pops = pops_.data;
    const S* const force = force_.data;
    const S bx = body_[0], by = body_[1], bz = body_[2];
    const S om_p = omega_p_, om_m = omega_m_;
    const VM last_mask = last_mask_;
    const bool last_partial = last_partial_;
    const bool x_row_end = box_.periodic(0) && !wrap_x_;
#pragma omp parallel for schedule(static)
    for (long z = 0; z < nz_; ++z) {
      for (long y = 0; y < ny_; ++y) {
        const long row = rowBase(y, z);
        const long frow = (z + 1) * fplane_ + (y + 1) * frow_;
        // A local copy: the compiler keeps it out of the stores' way (a pointer
        // to the shared table measured slower for FP64).
        long off[9];
        if constexpr (!Even) {
          long boundary_off[9];
          const long* const src = rowOffsets(y, z, boundary_off);
          for (int k = 0; k < 9; ++k) off[k] = src[k];
        }
        V out[Q];    // odd sweep: block b - 1's outgoing x-shifted populations (write)
        // One block; First, Last (of the row) and Masked (a partial last
        // block) are template flags so that the interior blocks run a loop
        // body without row-end branches.
        auto blockAt = [&]<bool First, bool Last, bool Masked>(long b) SOFTPAIR_INLINE_LAMBDA {
          S* const blk = pops + row + b * (Q * L);
          const long prev = First ? blockStep(b, -1) : -(Q * L), next = Last ? blockStep(b, +1) : Q * L;
          // The hardware prefetcher alone does not run far enough ahead of the
          // collision work, so ask for the 19 lines this sweep will touch a few
          // blocks downstream (even: the block itself; odd: the lines
          // (i, x + c_i) in the neighbouring rows). Harmless past the array end.
          if constexpr (Even) {
            const char* ahead = reinterpret_cast<const char*>(blk + kPrefetchBlocks * (Q * L));
            for (int k = 0; k < Q; ++k) __builtin_prefetch(ahead + 64 * k, 1, 3);
          } else {
            const S* ahead = blk + kPrefetchBlocks * (Q * L);
            auto touch = [&]<int I>() SOFTPAIR_INLINE_LAMBDA { __builtin_prefetch(ahead + off[rowIndex(c[I][1], c[I][2])] + I * L, 1, 3); };
            [&]<int... I>(std::integer_sequence<int, I...>) SOFTPAIR_INLINE_LAMBDA { (touch.template operator()<I>(), ...); }(
                std::make_integer_sequence<int, Q>{});
          }
          V g[Q];
          auto read = [&]<int I>() SOFTPAIR_INLINE_LAMBDA {
            if constexpr (Even) g[I] = load(blk + I * L);
            else {
              // incoming I comes from slot opposite(I) of node x - c_I
              constexpr int O = opposite(I), Sh = -c[I][0];
              const S* const p = blk + off[rowIndex(-c[I][1], -c[I][2])] + O * L;
              g[I] = loadShifted<Sh>(p, Sh > 0 ? next : prev);
            }
          };
          [&]<int... I>(std::integer_sequence<int, I...>) SOFTPAIR_INLINE_LAMBDA { (read.template operator()<I>(), ...); }(
              std::make_integer_sequence<int, Q>{});
          V Fx{}, Fy{}, Fz{};
          if constexpr (FM != ForceMode::None) { Fx += bx; Fy += by; Fz += bz; }
          if constexpr (FM == ForceMode::Field) {
            const S* fb = force + frow + b * (3 * L);
            Fx += load(fb); Fy += load(fb + L); Fz += load(fb + 2 * L);
          }
          // An unshifted line: v, but in a partial last block the lanes past nx keep p's contents.
          auto fluidLanes = [&](const S* p, V v) SOFTPAIR_INLINE_LAMBDA {
            if constexpr (Masked) return last_mask ? v : load(p);
            else return v;
          };
          auto write = [&]<int I>() SOFTPAIR_INLINE_LAMBDA {
            if constexpr (Even) {
              S* p = blk + opposite(I) * L;
              store(p, fluidLanes(p, g[I]));
            } else {
              constexpr int cx = c[I][0];
              S* p = blk + off[rowIndex(c[I][1], c[I][2])] + I * L;
              const long step = cx > 0 ? next : prev;
              if constexpr (cx == 0) store(p, fluidLanes(p, g[I]));
              else if constexpr (Masked) {
                // Hand over what block b - 1 left pending, then merge lane by lane.
                if constexpr (cx > 0) { if constexpr (!First) p[0] = out[I][L - 1]; }
                else if constexpr (!First) store(p + prev, __builtin_shuffle(out[I], g[I], shiftUp()));
                storeShifted<cx>(p, last_mask ? g[I] : loadShifted<cx>(p, step), step);
              } else if constexpr (cx > 0) {
                // x + 1: line b gets [last lane of block b - 1, lanes 0..L-2 of
                // this one], one aligned store; the row's first line keeps
                // lane 0 (its owner is the row's last node), and the last
                // lane goes to the next line when the row ends.
                store(p, First ? __builtin_shuffle(load(p), g[I], keepFirstThenShifted())
                               : __builtin_shuffle(out[I], g[I], shiftDown()));
                if constexpr (Last) p[step] = g[I][L - 1];
                out[I] = g[I];
              } else {
                // x - 1: line b - 1 is complete once lane 0 of this block is
                // known; the row's last line keeps its last lane (written at
                // b = 1 when x wraps, else the halo's).
                if constexpr (First) p[step + L - 1] = g[I][0];
                else store(p + prev, __builtin_shuffle(out[I], g[I], shiftUp()));
                if constexpr (Last) store(p, __builtin_shuffle(load(p), g[I], shiftedThenKeepLast()));
                out[I] = g[I];
              }
            }
          };
          // Each pair is written as soon as it is collided.
          collideThen<Trt>(g, Fx, Fy, Fz, om_p, om_m, [&]<int K>() SOFTPAIR_INLINE_LAMBDA {
            write.template operator()<K>();
            if constexpr (K > 0) write.template operator()<K + 1>();
          });
        };
        const long nb = fluid_blocks_;
        if (nb == 1) {
          if (last_partial) blockAt.template operator()<true, true, true>(1);
          else blockAt.template operator()<true, true, false>(1);
        } else {
          blockAt.template operator()<true, false, false>(1);
          for (long b = 2; b < nb; ++b) blockAt.template operator()<false, false, false>(b);
          if (last_partial) blockAt.template operator()<false, true, true>(nb);
          else blockAt.template operator()<false, true, false>(nb);
        }
        if (x_row_end) xPeriodicRowEnd<Even>(pops + row, y, z, off);
      }
    }
  }

  // Periodic x when nx is not a multiple of L (otherwise x wraps directly,
  // blockStep), fused into the sweep at the end of each row while its first
  // and last blocks are still in cache. The links through an x face (those
  // through a wall as well are wall links): a halo slot (j, h) and its image
  // (j, wrap(h)) lie in the same row. After the even sweep of row (y, z):
  // halo <- image in that row. In the odd sweep, row (y, z) has just written
  // its outgoing c_x != 0 populations into the x-halo lanes of rows
  // (y + c_y, z + c_z); image <- halo there. Those image slots belong to halo
  // nodes, so no other row touches them during the sweep.
  template <bool Even>
  SOFTPAIR_INLINE void xPeriodicRowEnd(S* row, long y, long z, const long* off) const {
    auto link = [&]<int J>() {
      constexpr int cx = c[J][0];
      if constexpr (cx != 0) {
        const long h = (cx < 0 ? x_halo_lo_ : x_halo_hi_) + J * L, i = (cx < 0 ? x_image_lo_ : x_image_hi_) + J * L;
        if constexpr (Even) row[h] = row[i];
        else {
          const long ty = y + c[J][1], tz = z + c[J][2];
          if ((!wraps(1) && (ty < 0 || ty >= ny_)) || (!wraps(2) && (tz < 0 || tz >= nz_)))
            return;  // into a wall's halo row: a wall link (applyFaces, rest_)
          S* const t = row + off[rowIndex(c[J][1], c[J][2])];
          t[i] = t[h];
        }
      }
    };
    [&]<int... I>(std::integer_sequence<int, I...>) SOFTPAIR_INLINE_LAMBDA { (link.template operator()<I>(), ...); }(
        std::make_integer_sequence<int, Q>{});
  }

  // The links from boundary fluid nodes into the halo, by the kinds of the
  // faces they cross. A link through a bounce-back wall bounces back (also
  // when it crosses a symmetry plane too: in the mirrored full box it still
  // ends in that wall); one through symmetry planes only is reflected
  // specularly; one through periodic faces only needs no list.
  void buildLinks() {
    x_halo_lo_ = slot(0, -1, 0, 0) - rowBase(0, 0);
    x_image_lo_ = slot(0, nx_ - 1, 0, 0) - rowBase(0, 0);
    x_halo_hi_ = slot(0, nx_, 0, 0) - rowBase(0, 0);
    x_image_hi_ = slot(0, 0, 0, 0) - rowBase(0, 0);
    const long n3[3] = {nx_, ny_, nz_};
    for (long z = 0; z < nz_; ++z)
      for (long y = 0; y < ny_; ++y)
        for (long x = 0; x < nx_; ++x) {
          if (x > 0 && x < nx_ - 1 && y > 0 && y < ny_ - 1 && z > 0 && z < nz_ - 1) continue;
          const long p[3] = {x, y, z};
          for (int j = 1; j < Q; ++j) {
            long h[3];
            Vec3 uw{0, 0, 0};
            int crossed_walls = 0;
            unsigned mirrored = 0;  // axes whose symmetry face the link crosses
            for (int a = 0; a < 3; ++a) {
              h[a] = p[a] + c[j][a];
              if (h[a] >= 0 && h[a] < n3[a]) continue;
              const auto& f = box_.face(a, h[a] < 0 ? boundary::Low : boundary::High);
              if (f.kind == FaceKind::BounceBack) {
                for (int b = 0; b < 3; ++b) uw[b] += f.wall_velocity[b];
                ++crossed_walls;
              } else if (f.kind == FaceKind::Symmetry) {
                mirrored |= 1u << a;
              }
            }
            // Periodic links need no list: wrapped axes are addressed directly,
            // and an unwrapped periodic x is xPeriodicRowEnd's.
            if (crossed_walls == 0 && mirrored == 0) continue;
            // The halo slot lies in the wrapped row on periodic axes.
            const auto halo = std::uint32_t(slot(j, wrapped(h[0], 0), wrapped(h[1], 1), wrapped(h[2], 2)));
            const bool x_inside = h[0] >= 0 && h[0] < n3[0];
            if (crossed_walls > 0) {
              // A link through an edge crosses two walls: use their mean velocity.
              double cu = 0;
              for (int b = 0; b < 3; ++b) cu += c[j][b] * uw[b] / crossed_walls;
              wall_.push_back({halo, std::uint32_t(slot(opposite(j), x, y, z)), std::uint8_t(j),
                               S(-2.0 * w[j] * cu / cs2)});
              // Through one y or z wall (and maybe periodic axes): the face lines (applyFaces).
              const bool face = crossed_walls == 1 && mirrored == 0 && (x_inside || box_.periodic(0));
              if (!face) rest_.push_back(wall_.back());
              continue;
            }
            // Specular reflection: the population arriving at p in direction
            // opposite(j) is, in the mirrored full box, the one leaving the
            // halo node h in that direction; h is the mirror image of the
            // fluid node m (h with each crossed mirror axis folded back), whose
            // outgoing reflected(opposite(j)) sits, after an even step, in its
            // slot reflected(j).
            long m[3];
            for (int a = 0; a < 3; ++a)
              m[a] = (mirrored >> a) & 1u ? (h[a] < 0 ? -1 - h[a] : 2 * n3[a] - 1 - h[a]) : wrap(h[a], a);
            const WallLink<S> link{halo, std::uint32_t(slot(reflected(j, mirrored), m[0], m[1], m[2])), std::uint8_t(j),
                                   S(0)};
            // Through one y or z mirror plane with x not crossed (or wrapped
            // directly): the halo line is the mirrored line itself, the face lines (applyFaces).
            // Through one y or z mirror plane, x not crossed or wrapped directly
            // (the other axis then is inside or periodic): the face lines (applyFaces).
            const bool face = (mirrored == 2u || mirrored == 4u) && (x_inside || wrap_x_);
            if (!face) rest_.push_back(link);
          }
        }
  }

  // The y and z faces, line by line (fill: halo <- fluid after even steps;
  // otherwise fluid <- halo). Whole lines are written: lanes a fluid node
  // does not own get harmless values (their owner lies outside the box, or
  // the slot belongs to a link through an edge or an x face, which stays in
  // rest_ and is applied afterwards, overwriting it).
  //  - Bounce-back: the halo slot (j, p + c_j) of a wall-adjacent fluid node p
  //    holds f_opp(j)(p) plus the moving-wall term. Along x the halo line is
  //    the fluid line shifted by c_jx lanes (the odd sweep's shifted loads,
  //    wrapping round the row when x wraps); the other wall-normal axis may be
  //    periodic (the halo row is then the wrapped one).
  //  - Symmetry: the halo slot (j, h) holds slot reflected(j) of h's mirror
  //    node, which lies in the same x lane and, across the face, in the same
  //    row of the other axis: an unshifted line copy (buildLinks).
  // One line pass of applyFaces: direction j through face (A, side), over the
  // rows t of the other wall-normal axis B.
  struct FaceLines {
    int A, B, j, k;  // k: reflected(j) (symmetry) or opposite(j) (bounce-back)
    int sgn;         // -1 low face, +1 high face
    long layer;      // the fluid layer next to the face
    bool symmetry;
    S corr;          // moving-wall term (bounce-back)
  };

  void buildFaceLines() {
    const long n3[3] = {nx_, ny_, nz_};
    face_rows_.assign(1, 0);
    for (int A = 1; A <= 2; ++A)
      for (int side = boundary::Low; side <= boundary::High; ++side) {
        const auto& face = box_.face(A, side);
        if (face.kind == FaceKind::Periodic) continue;
        const int sgn = side == boundary::Low ? -1 : 1;
        const auto& uw = face.wall_velocity;
        for (int j = 1; j < Q; ++j) {
          if (c[j][A] != sgn) continue;
          const bool sym = face.kind == FaceKind::Symmetry;
          face_lines_.push_back({A, 3 - A, j, sym ? reflected(j, 1u << A) : opposite(j), sgn,
                                 side == boundary::Low ? 0 : n3[A] - 1, sym,
                                 S(sym ? 0.0 : -2.0 * w[j] * (c[j][0] * uw[0] + c[j][1] * uw[1] + c[j][2] * uw[2]) / cs2)});
          face_rows_.push_back(face_rows_.back() + n3[3 - A]);
        }
      }
  }

  // The y and z faces, line by line (fill: halo <- fluid after even steps;
  // otherwise fluid <- halo), then the links of rest_, all in one parallel
  // region (a fork per face and direction cost more than the lines at small
  // boxes). The line passes write disjoint slots, so they need no order among
  // themselves. Whole lines are written: lanes a fluid node does not own get
  // harmless values (their owner lies outside the box, or the slot belongs to
  // a link through an edge or an x face, which stays in rest_ and is applied
  // after the barrier, overwriting it).
  //  - Bounce-back: the halo slot (j, p + c_j) of a wall-adjacent fluid node p
  //    holds f_opp(j)(p) plus the moving-wall term. Along x the halo line is
  //    the fluid line shifted by c_jx lanes (the odd sweep's shifted loads,
  //    wrapping round the row when x wraps); the other wall-normal axis may be
  //    periodic (the halo row is then the wrapped one).
  //  - Symmetry: the halo slot (j, h) holds slot reflected(j) of h's mirror
  //    node, which lies in the same x lane and, across the face, in the same
  //    row of the other axis: an unshifted line copy (buildLinks).
  void applyFaces(bool fill) {
    S* const p = pops_.data;
    const long n3[3] = {nx_, ny_, nz_};
    const long lines = face_rows_.back(), nw = long(rest_.size());
#pragma omp parallel if (lines + nw > 0)
    {
#pragma omp for schedule(static)
      for (long q = 0; q < lines; ++q) {
        const std::size_t n = std::size_t(std::upper_bound(face_rows_.begin(), face_rows_.end(), q) - face_rows_.begin()) - 1;
        const FaceLines& f = face_lines_[n];
        const long t = q - face_rows_[n];
        const int A = f.A, B = f.B, j = f.j, cx = c[j][0];
        const bool b_open = !box_.periodic(B);  // rows past B's faces are edges: rest_
        if (f.symmetry) {
          if (b_open && (t - c[j][B] < 0 || t - c[j][B] >= n3[B])) continue;  // an edge: rest_
          const long hy = A == 1 ? f.layer + f.sgn : t, hz = A == 1 ? t : f.layer + f.sgn;
          const long fy = A == 1 ? f.layer : t, fz = A == 1 ? t : f.layer;
          S* const halo = p + rowBase(hy, hz) + j * L;
          S* const fluid = p + rowBase(fy, fz) + f.k * L;
          for (long b = 1; b <= fluid_blocks_; ++b) {
            if (fill) store(halo + b * (Q * L), load(fluid + b * (Q * L)));
            else store(fluid + b * (Q * L), load(halo + b * (Q * L)));
          }
          continue;
        }
        if (b_open && (t + c[j][B] < 0 || t + c[j][B] >= n3[B])) continue;  // an edge: rest_
        const long y = A == 1 ? f.layer : t, z = A == 1 ? t : f.layer;
        S* const fluid = p + rowBase(y, z) + f.k * L;
        S* const halo = p + rowBase(wrapped(y + c[j][1], 1), wrapped(z + c[j][2], 2)) + j * L;
        if (fill) {
          // halo lane x + c_jx <- fluid lane x, for x in [0, nx): blocks 0..last+1 as needed
          // (with wrapped x, lanes past either end are the other end's: blocks 1..last)
          const long b0 = cx < 0 && !wrap_x_ ? 0 : 1, b1 = cx > 0 && !wrap_x_ ? fluid_blocks_ + 1 : fluid_blocks_;
          for (long b = b0; b <= b1; ++b) {
            const S* src = fluid + b * (Q * L);
            const V v = cx < 0 ? loadShifted<1>(src, blockStep(b, 1))
                               : cx > 0 ? loadShifted<-1>(src, blockStep(b, -1)) : load(src);
            store(halo + b * (Q * L), v + f.corr);
          }
        } else {
          for (long b = 1; b <= fluid_blocks_; ++b) {
            const S* src = halo + b * (Q * L);
            const V v = cx < 0 ? loadShifted<-1>(src, blockStep(b, -1))
                               : cx > 0 ? loadShifted<1>(src, blockStep(b, 1)) : load(src);
            store(fluid + b * (Q * L), v + f.corr);
          }
        }
      }
      // (the implicit barrier: the links below overwrite what the lines left)
#pragma omp for schedule(static)
      for (long k = 0; k < nw; ++k) {
        const auto& l = rest_[k];
        if (fill) p[l.halo] = p[l.fluid] + l.correction;
        else p[l.fluid] = p[l.halo] + l.correction;
      }
    }
  }

  // After an even step the outgoing populations sit in their node's swapped
  // slots; put into each halo slot the population that the odd step will read.
  // Only walls and mirror planes need it: periodic axes are addressed
  // directly by the sweep.
  void fillHaloAfterEven() { applyFaces(true); }

  // After an odd step the halo holds what streamed into the walls and mirror
  // planes: bounce (or reflect) it back into the fluid.
  void returnHaloAfterOdd() { applyFaces(false); }

  const long nx_, ny_, nz_;
  const long fluid_blocks_, blocks_per_row_;
  const long row_, plane_, frow_, fplane_;
  AlignedArray<S> pops_;
  AlignedArray<S> force_;
  S omega_p_, omega_m_;
  S body_[3];
  ForceMode mode_;
  VM last_mask_{};
  bool last_partial_ = false;
  bool wrap_x_ = false;  // x periodic and nx a multiple of L: the row's ends are each other's neighbours
  long interior_off_[9] = {};  // neighbourRows of a row off the wrapped faces
  long x_halo_lo_ = 0, x_image_lo_ = 0, x_halo_hi_ = 0, x_image_hi_ = 0;  // lane offsets in a row
  std::vector<WallLink<S>> wall_;  // every bounce-back link (momentum exchange)
  std::vector<WallLink<S>> rest_;  // the bounce-back and mirror links the face lines do not cover
  std::vector<FaceLines> face_lines_;
  std::vector<long> face_rows_;  // prefix sums of the face lines' row counts
};

}  // namespace

std::unique_ptr<Fluid> Fluid::create(const boundary::Box& box, const FluidParams& params) {
  box.validate();
  params.validate();
  if (params.precision == Precision::FP64) return std::make_unique<FluidT<double>>(box, params);
  return std::make_unique<FluidT<float>>(box, params);
}

}  // namespace softpair::lattice
