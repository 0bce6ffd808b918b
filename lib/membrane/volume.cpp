#include "membrane/volume.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace softpair::membrane {

namespace {

// Origin for the face integrals: the first vertex. Any origin is exact in
// exact arithmetic; one on the mesh keeps the terms small for a capsule far
// from the coordinate origin (unwrapped periodic coordinates can be large).
Vec3 origin(const std::vector<Vec3>& x) { return x.empty() ? Vec3::Zero() : x[0]; }

}  // namespace

double enclosedVolume(const std::vector<Vec3>& x, const std::vector<Face>& faces) {
  const Vec3 o = origin(x);
  double v6 = 0;
  for (const auto& f : faces) v6 += (x[f[0]] - o).dot((x[f[1]] - o).cross(x[f[2]] - o));
  return v6 / 6.0;
}

double surfaceArea(const std::vector<Vec3>& x, const std::vector<Face>& faces) {
  double a2 = 0;
  for (const auto& f : faces) a2 += faceNormal(x, f).norm();
  return 0.5 * a2;
}

VolumeMoments volumeMoments(const std::vector<Vec3>& x, const std::vector<Face>& faces) {
  const Vec3 o = origin(x);
  // Signed tetrahedron (o, p1, p2, p3) with p relative to o:
  //   volume v = p1·(p2×p3)/6, first moment v (p1+p2+p3)/4,
  //   second moment ∫ r rᵀ dV = v/20 (Σ pk pkᵀ + s sᵀ), s = p1+p2+p3
  // (the origin vertex contributes zero to both sums).
  double V = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& f : faces) {
    const Vec3 p1 = x[f[0]] - o, p2 = x[f[1]] - o, p3 = x[f[2]] - o;
    const double v = p1.dot(p2.cross(p3)) / 6.0;
    const Vec3 s = p1 + p2 + p3;
    V += v;
    first += v * s / 4.0;
    second += v / 20.0 * (p1 * p1.transpose() + p2 * p2.transpose() + p3 * p3.transpose() + s * s.transpose());
  }
  if (!(V > 0))
    throw std::runtime_error("volumeMoments: enclosed volume " + std::to_string(V) +
                             " is not positive (inward mesh or broken capsule)");
  VolumeMoments m;
  m.volume = V;
  const Vec3 cr = first / V;  // centroid relative to o
  m.centroid = o + cr;
  // Parallel-axis shift of the second moment to the centroid.
  const Mat3 S = second - V * cr * cr.transpose();
  m.inertia = S.trace() * Mat3::Identity() - S;
  return m;
}

EquivalentEllipsoid equivalentEllipsoid(const VolumeMoments& m) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(m.inertia);
  const Vec3 I = es.eigenvalues();  // ascending: the smallest moment belongs to the longest axis
  const Mat3 vec = es.eigenvectors();
  const double tr = I.sum();
  EquivalentEllipsoid e;
  for (int i = 0; i < 3; ++i) {
    // I_j + I_k - I_i = tr - 2 I_i
    const double q = 5.0 / (2.0 * m.volume) * (tr - 2.0 * I[i]);
    e.semiAxes[i] = std::sqrt(std::max(q, 0.0));
    e.axes.col(i) = vec.col(i);
  }
  return e;  // eigenvalues ascending => semi-axes descending
}

TaylorDeformation taylorDeformation(const VolumeMoments& m, const Vec3& flowIn, const Vec3& gradIn) {
  const Vec3 flow = flowIn.normalized();
  const Vec3 grad = (gradIn - gradIn.dot(flow) * flow).normalized();
  const Vec3 normal = flow.cross(grad);
  const auto e = equivalentEllipsoid(m);
  int out = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(e.axes.col(i).dot(normal)) > std::abs(e.axes.col(out).dot(normal))) out = i;
  int iL = -1, iB = -1;
  for (int i = 0; i < 3; ++i) {
    if (i == out) continue;
    if (iL < 0) iL = i; else iB = i;
  }
  if (e.semiAxes[iB] > e.semiAxes[iL]) std::swap(iL, iB);
  TaylorDeformation t;
  t.L = e.semiAxes[iL];
  t.B = e.semiAxes[iB];
  t.D = (t.L - t.B) / (t.L + t.B);
  const Vec3 ax = e.axes.col(iL);
  double ang = std::atan2(ax.dot(grad), ax.dot(flow));
  // An axis has no direction: fold into (-π/2, π/2].
  constexpr double pi = std::numbers::pi;
  if (ang > pi / 2) ang -= pi;
  if (ang <= -pi / 2) ang += pi;
  t.inclination = ang;
  return t;
}

TaylorDeformation profileDeformation(const std::vector<Vec3>& x, const std::vector<Face>& faces, const Vec3& centre,
                                     const Vec3& flowIn, const Vec3& gradIn) {
  const Vec3 flow = flowIn.normalized();
  const Vec3 grad = (gradIn - gradIn.dot(flow) * flow).normalized();
  const Vec3 normal = flow.cross(grad);
  double rmax = 0, rmin = std::numeric_limits<double>::infinity(), ang = 0;
  int crossings = 0;
  for (const auto& f : faces)
    for (int e = 0; e < 3; ++e) {
      const Vec3& p = x[f[e]];
      const Vec3& q = x[f[(e + 1) % 3]];
      const double sp = (p - centre).dot(normal), sq = (q - centre).dot(normal);
      if ((sp < 0) == (sq < 0)) continue;  // both on one side (an edge is seen from both faces: harmless)
      const Vec3 c = p + (sp / (sp - sq)) * (q - p) - centre;
      const double r = c.norm();
      ++crossings;
      rmin = std::min(rmin, r);
      if (r > rmax) {
        rmax = r;
        ang = std::atan2(c.dot(grad), c.dot(flow));
      }
    }
  if (crossings < 3) throw std::runtime_error("profileDeformation: the plane misses the membrane");
  constexpr double pi = std::numbers::pi;
  if (ang > pi / 2) ang -= pi;
  if (ang <= -pi / 2) ang += pi;
  TaylorDeformation t;
  t.L = rmax;
  t.B = rmin;
  t.D = (rmax - rmin) / (rmax + rmin);
  t.inclination = ang;
  return t;
}

double volumePenaltyEnergy(const std::vector<Vec3>& x, const std::vector<Face>& faces, double V0,
                           double kv) {
  const double dV = enclosedVolume(x, faces) - V0;
  return kv * dV * dV / (2.0 * V0);
}

double addVolumePenaltyForces(const std::vector<Vec3>& x, const std::vector<Face>& faces, double V0,
                              double kv, std::vector<Vec3>& f) {
  if (f.size() != x.size()) throw std::invalid_argument("addVolumePenaltyForces: size mismatch");
  const double V = enclosedVolume(x, faces);
  const double dV = V - V0;
  const double k = -kv * dV / V0 / 6.0;
  const Vec3 o = origin(x);
  // ∂/∂x_i of (x_i - o)·((x_j - o)×(x_k - o)) is (x_j - o)×(x_k - o); o is held
  // fixed (the volume does not depend on it), so this is the exact gradient.
  for (const auto& fc : faces) {
    const Vec3 p0 = x[fc[0]] - o, p1 = x[fc[1]] - o, p2 = x[fc[2]] - o;
    f[fc[0]] += k * p1.cross(p2);
    f[fc[1]] += k * p2.cross(p0);
    f[fc[2]] += k * p0.cross(p1);
  }
  return kv * dV * dV / (2.0 * V0);
}

}  // namespace softpair::membrane
