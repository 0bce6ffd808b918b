#include "membrane/bending.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace softpair::membrane {

namespace {

constexpr double kSqrt3 = std::numbers::sqrt3;

// Wraps an angle difference into (-π, π].
double wrapAngle(double d) {
  constexpr double pi = std::numbers::pi;
  while (d > pi) d -= 2 * pi;
  while (d <= -pi) d += 2 * pi;
  return d;
}

// Three doubles in registers: the per-edge arithmetic below written on
// Eigen's Vec3 compiled (GCC 12, -O3 -march=native) into 8-byte stores reloaded as
// 16-byte pairs, store-forwarding stalls that took about half of the bending
// time (perf annotate, session 14). The same formulas, component by component.
struct R3 {
  double x, y, z;
};
inline R3 operator-(const R3& a, const R3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline R3 operator*(double k, const R3& a) { return {k * a.x, k * a.y, k * a.z}; }
inline R3 operator+(const R3& a, const R3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline double dot(const R3& a, const R3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline R3 cross(const R3& a, const R3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline R3 load(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline void store(Vec3& out, const R3& v) { out = Vec3(v.x, v.y, v.z); }

// The hinge at edge e: its vector, the two faces' unnormalised normals, its
// length and its angle. One out-of-line function for both the angle and the
// forces, so that the two round alike (no contraction into FMAs that differs
// between inlined copies): a rest shape is then exactly free of force.
[[gnu::noinline]] double hinge(const std::vector<Vec3>& x, const Edge& e, R3& edge, R3& nA, R3& nB, double& len) {
  const R3 a = load(x[e.a]), b = load(x[e.b]), c = load(x[e.c]), d = load(x[e.d]);
  edge = b - a;
  nA = cross(edge, c - a);  // face A = (a, b, c)
  nB = cross(a - b, d - b);  // face B = (b, a, d)
  len = std::sqrt(dot(edge, edge));
  // With unnormalised normals both atan2 arguments carry the same positive
  // factor |nA||nB||edge|, so no normalisation is needed.
  return std::atan2(dot(cross(nA, nB), edge), dot(nA, nB) * len);
}

}  // namespace

double dihedralAngle(const std::vector<Vec3>& x, const Edge& e) {
  R3 edge, nA, nB;
  double len;
  return hinge(x, e, edge, nA, nB, len);
}

std::vector<double> restAngles(const std::vector<Vec3>& x, const std::vector<Edge>& edges,
                               bool flat) {
  std::vector<double> t(edges.size(), 0.0);
  if (!flat)
    for (size_t i = 0; i < edges.size(); ++i) t[i] = dihedralAngle(x, edges[i]);
  return t;
}

double edgeBendingEnergy(const std::vector<Vec3>& x, const Edge& e, double theta0, double kb) {
  const double d = wrapAngle(dihedralAngle(x, e) - theta0);
  return kSqrt3 * kb * d * d;
}

double edgeBendingForces(const std::vector<Vec3>& x, const Edge& e, double theta0, double kb,
                         Vec3 (&force)[4]) {
  R3 edge, nA, nB;
  double len;
  const double theta = hinge(x, e, edge, nA, nB, len);
  const double nA2 = dot(nA, nA), nB2 = dot(nB, nB);
  if (!(len > 0) || !(nA2 > 0) || !(nB2 > 0))
    throw std::runtime_error("bending: degenerate face at edge (" + std::to_string(e.a) + ", " +
                             std::to_string(e.b) + ")");
  const R3 a = load(x[e.a]), b = load(x[e.b]), c = load(x[e.c]), d = load(x[e.d]);
  const double dtheta = wrapAngle(theta - theta0);

  // Gradient of the dihedral angle (derived for this sign convention, the same
  // structure as Bridson et al., SCA 2003, eq. for u1..u4): moving an opposite
  // vertex along its face normal flattens the hinge,
  //   ∂θ/∂c = -|e| nA/|nA|²,  ∂θ/∂d = -|e| nB/|nB|²,
  // and the edge vertices take the lever-arm weighted remainder, so that the
  // four gradients sum to zero and exert no torque:
  //   ∂θ/∂a = -[(c - b)·e nA/|nA|² + (d - b)·e nB/|nB|²]/|e|,
  //   ∂θ/∂b = +[(c - a)·e nA/|nA|² + (d - a)·e nB/|nB|²]/|e|.
  // (one division each for 1/|nA|², 1/|nB|² and 1/|e|: divisions dominate the
  // arithmetic here)
  const double inv_len = 1.0 / len;
  const R3 uA = (1.0 / nA2) * nA, uB = (1.0 / nB2) * nB;
  // E = √3 κb Δθ², F = -2√3 κb Δθ ∇θ.
  const double k = -2.0 * kSqrt3 * kb * dtheta;
  const R3 gc = (-len) * uA;
  const R3 gd = (-len) * uB;
  const R3 ga = (-inv_len) * (dot(c - b, edge) * uA + dot(d - b, edge) * uB);
  const R3 gb = inv_len * (dot(c - a, edge) * uA + dot(d - a, edge) * uB);
  store(force[0], k * ga);
  store(force[1], k * gb);
  store(force[2], k * gc);
  store(force[3], k * gd);
  return kSqrt3 * kb * dtheta * dtheta;
}

double bendingEnergy(const std::vector<Vec3>& x, const std::vector<Edge>& edges,
                     const std::vector<double>& theta0, double kb) {
  if (theta0.size() != edges.size()) throw std::invalid_argument("bendingEnergy: theta0 size mismatch");
  double E = 0;
  for (size_t i = 0; i < edges.size(); ++i) E += edgeBendingEnergy(x, edges[i], theta0[i], kb);
  return E;
}

double addBendingForces(const std::vector<Vec3>& x, const std::vector<Edge>& edges,
                        const std::vector<double>& theta0, double kb, std::vector<Vec3>& f) {
  if (theta0.size() != edges.size())
    throw std::invalid_argument("addBendingForces: theta0 size mismatch");
  if (f.size() != x.size()) throw std::invalid_argument("addBendingForces: force array size mismatch");
  double E = 0;
  Vec3 fe[4];
  for (size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    E += edgeBendingForces(x, e, theta0[i], kb, fe);
    f[e.a] += fe[0];
    f[e.b] += fe[1];
    f[e.c] += fe[2];
    f[e.d] += fe[3];
  }
  return E;
}

double julicherBendingEnergy(const std::vector<Vec3>& x, const std::vector<Face>& faces,
                             const std::vector<Edge>& edges, double kb) {
  std::vector<double> M(x.size(), 0.0), A(x.size(), 0.0);
  for (const auto& e : edges) {
    const double q = 0.25 * (x[e.b] - x[e.a]).norm() * dihedralAngle(x, e);
    M[e.a] += q;
    M[e.b] += q;
  }
  for (const auto& f : faces) {
    const double a3 = 0.5 * faceNormal(x, f).norm() / 3.0;
    for (int k = 0; k < 3; ++k) A[f[k]] += a3;
  }
  double E = 0;
  for (size_t v = 0; v < x.size(); ++v)
    if (A[v] > 0) E += 2.0 * kb * M[v] * M[v] / A[v];
  return E;
}

}  // namespace softpair::membrane
