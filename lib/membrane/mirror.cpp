#include "membrane/mirror.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace softpair::membrane {

void MeshMirror::symmetrise(std::vector<Vec3>& x) const {
  for (std::size_t v = 0; v < x.size(); ++v)
    if (!kept[v]) x[v] = reflect(x[vertexTwin[v]]);
    else if (vertexTwin[v] == int(v)) x[v][axis] = plane;  // its normal velocity is zero up to round-off
}

std::optional<MeshMirror> findMirror(const std::vector<Vec3>& x, const std::vector<Face>& faces,
                                     const std::vector<Edge>& edges, int axis, double plane, int keep, double tol) {
  if (axis < 0 || axis > 2 || (keep != 1 && keep != -1) || !(tol >= 0))
    throw std::invalid_argument("findMirror: axis must be 0-2, keep +-1, tol >= 0");
  MeshMirror m;
  m.axis = axis;
  m.plane = plane;
  m.keep = keep;
  const int n = int(x.size());
  // Vertices sorted along another axis (unchanged by the reflection): a
  // vertex's twin lies within tol of it there.
  const int s = (axis + 1) % 3;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return x[a][s] < x[b][s] || (x[a][s] == x[b][s] && a < b); });
  std::vector<double> key(n);
  for (int i = 0; i < n; ++i) key[i] = x[order[i]][s];
  m.vertexTwin.assign(n, -1);
  m.kept.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    const Vec3 r = m.reflect(x[v]);
    const double side = keep * (x[v][axis] - plane);
    if (std::fabs(side) <= tol) {  // on the plane: its own twin
      m.vertexTwin[v] = v;
      m.kept[v] = 1;
      continue;
    }
    m.kept[v] = side > 0;
    auto it = std::lower_bound(key.begin(), key.end(), r[s] - tol);
    int best = -1;
    double best_d = tol;
    for (; it != key.end() && *it <= r[s] + tol; ++it) {
      const int u = order[std::size_t(it - key.begin())];
      const double d = (x[u] - r).cwiseAbs().maxCoeff();
      if (u != v && d <= best_d) {
        best = u;
        best_d = d;
      }
    }
    if (best < 0) return std::nullopt;
    m.vertexTwin[v] = best;
  }
  for (int v = 0; v < n; ++v)
    if (m.vertexTwin[m.vertexTwin[v]] != v) return std::nullopt;
  // Faces and edges by their (sorted) vertex sets.
  std::map<std::array<int, 3>, int> faceOf;
  for (int f = 0; f < int(faces.size()); ++f) {
    std::array<int, 3> k = {faces[f][0], faces[f][1], faces[f][2]};
    std::sort(k.begin(), k.end());
    faceOf[k] = f;
  }
  m.faceTwin.assign(faces.size(), -1);
  for (int f = 0; f < int(faces.size()); ++f) {
    std::array<int, 3> k = {m.vertexTwin[faces[f][0]], m.vertexTwin[faces[f][1]], m.vertexTwin[faces[f][2]]};
    std::sort(k.begin(), k.end());
    const auto it = faceOf.find(k);
    if (it == faceOf.end()) return std::nullopt;
    m.faceTwin[f] = it->second;
    if (it->second >= f) m.faces.push_back(f);
  }
  std::map<std::array<int, 2>, int> edgeOf;
  for (int e = 0; e < int(edges.size()); ++e) edgeOf[{std::min(edges[e].a, edges[e].b), std::max(edges[e].a, edges[e].b)}] = e;
  m.edgeTwin.assign(edges.size(), -1);
  for (int e = 0; e < int(edges.size()); ++e) {
    const int a = m.vertexTwin[edges[e].a], b = m.vertexTwin[edges[e].b];
    const auto it = edgeOf.find({std::min(a, b), std::max(a, b)});
    if (it == edgeOf.end()) return std::nullopt;
    m.edgeTwin[e] = it->second;
    if (it->second >= e) m.edges.push_back(e);
  }
  return m;
}

}  // namespace softpair::membrane
