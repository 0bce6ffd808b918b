#include "membrane/mesh.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace softpair::membrane {

namespace {

// The regular icosahedron on the unit sphere. The 12 vertices are the cyclic
// permutations of (0, ±1, ±φ); the face list is written without caring for
// orientation, which is fixed afterwards (the solid is convex and centred at
// the origin, so a face is outward iff its normal points away from the origin).
Mesh unitIcosahedron() {
  const double p = 0.5 * (1.0 + std::sqrt(5.0));
  Mesh m;
  m.vertices = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& f : m.faces) {
    const Vec3 centroid = m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]];
    if (faceNormal(m.vertices, f).dot(centroid) < 0) std::swap(f[1], f[2]);
  }
  return m;
}

// One refinement step: each face (a, b, c) becomes (a, ab, ca), (b, bc, ab),
// (c, ca, bc), (ab, bc, ca), which keeps the orientation. Midpoints are shared
// between neighbouring faces through a map keyed by the sorted vertex pair.
Mesh refine(const Mesh& in) {
  Mesh out;
  out.vertices = in.vertices;
  out.faces.reserve(4 * in.faces.size());
  std::map<std::pair<int, int>, int> midpoint;
  auto mid = [&](int i, int j) {
    const auto key = std::minmax(i, j);
    auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    const Vec3 m = (in.vertices[i] + in.vertices[j]).normalized();
    out.vertices.push_back(m);
    const int id = static_cast<int>(out.vertices.size()) - 1;
    midpoint.emplace(key, id);
    return id;
  };
  for (const auto& f : in.faces) {
    const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
    out.faces.push_back({f[0], ab, ca});
    out.faces.push_back({f[1], bc, ab});
    out.faces.push_back({f[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

[[noreturn]] void offError(const std::string& path, int line, const std::string& what) {
  std::ostringstream os;
  os << "OFF file '" << path << "'";
  if (line > 0) os << ", line " << line;
  os << ": " << what;
  throw std::runtime_error(os.str());
}

// Reads the next non-empty, non-comment line; returns false at end of file.
bool nextLine(std::istream& in, std::string& out, int& lineNo) {
  std::string raw;
  while (std::getline(in, raw)) {
    ++lineNo;
    const auto hash = raw.find('#');
    if (hash != std::string::npos) raw.erase(hash);
    if (raw.find_first_not_of(" \t\r") != std::string::npos) {
      out = raw;
      return true;
    }
  }
  return false;
}

// True if the stream holds nothing but whitespace from here on.
bool onlySpaceLeft(std::istringstream& s) {
  s >> std::ws;
  return s.eof();
}

}  // namespace

Mesh icosphere(int subdivisions, double radius, const Vec3& centre) {
  if (subdivisions < 0 || subdivisions > 8)
    throw std::invalid_argument("icosphere: subdivisions must be in [0, 8], got " +
                                std::to_string(subdivisions));
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("icosphere: radius must be positive and finite");
  Mesh m = unitIcosahedron();
  for (int k = 0; k < subdivisions; ++k) m = refine(m);
  for (auto& v : m.vertices) v = centre + radius * v;
  return m;
}

Mesh loadOff(const std::string& path) {
  std::ifstream in(path);
  if (!in) offError(path, 0, "cannot open file");
  int lineNo = 0;
  std::string line;
  if (!nextLine(in, line, lineNo)) offError(path, lineNo, "empty file, expected 'OFF' header");
  std::istringstream head(line);
  std::string tag;
  head >> tag;
  if (tag != "OFF") offError(path, lineNo, "expected 'OFF' header, found '" + tag + "'");
  // The counts may follow the header on the same line.
  if (onlySpaceLeft(head)) {
    if (!nextLine(in, line, lineNo)) offError(path, lineNo, "missing vertex/face counts");
    head = std::istringstream(line);
  }
  long nv = -1, nf = -1, ne = 0;
  if (!(head >> nv >> nf)) offError(path, lineNo, "expected 'nVertices nFaces nEdges'");
  head >> ne;  // the edge count is optional and ignored
  if (nv < 3 || nf < 1) offError(path, lineNo, "implausible counts (need >= 3 vertices, >= 1 face)");
  if (nv > 100000000 || nf > 200000000) offError(path, lineNo, "counts too large");

  Mesh m;
  m.vertices.reserve(nv);
  for (long i = 0; i < nv; ++i) {
    if (!nextLine(in, line, lineNo))
      offError(path, lineNo, "file ends after " + std::to_string(i) + " of " +
                                 std::to_string(nv) + " vertices");
    std::istringstream s(line);
    double x, y, z;
    if (!(s >> x >> y >> z)) offError(path, lineNo, "expected three coordinates for vertex " + std::to_string(i));
    if (!onlySpaceLeft(s)) offError(path, lineNo, "trailing text after vertex " + std::to_string(i));
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      offError(path, lineNo, "non-finite coordinate in vertex " + std::to_string(i));
    m.vertices.emplace_back(x, y, z);
  }
  m.faces.reserve(nf);
  for (long i = 0; i < nf; ++i) {
    if (!nextLine(in, line, lineNo))
      offError(path, lineNo, "file ends after " + std::to_string(i) + " of " +
                                 std::to_string(nf) + " faces");
    std::istringstream s(line);
    long n;
    if (!(s >> n)) offError(path, lineNo, "expected vertex count of face " + std::to_string(i));
    if (n != 3) offError(path, lineNo, "face " + std::to_string(i) + " has " + std::to_string(n) +
                                           " vertices; only triangles are supported");
    long idx[3];
    if (!(s >> idx[0] >> idx[1] >> idx[2]))
      offError(path, lineNo, "expected three vertex indices for face " + std::to_string(i));
    // Colour values may follow the indices in OFF; they are allowed and ignored.
    for (long k : idx)
      if (k < 0 || k >= nv)
        offError(path, lineNo, "face " + std::to_string(i) + " uses vertex index " +
                                   std::to_string(k) + " outside [0, " + std::to_string(nv) + ")");
    m.faces.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[1]), static_cast<int>(idx[2])});
  }
  return m;
}

void saveOff(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write OFF file '" + path + "'");
  out << "OFF\n" << mesh.numVertices() << ' ' << mesh.numFaces() << " 0\n";
  out << std::setprecision(17);
  for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : mesh.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  if (!out) throw std::runtime_error("error while writing OFF file '" + path + "'");
}

std::vector<Edge> buildEdges(const Mesh& mesh) {
  // Map from undirected edge to its index in the table; the directed
  // traversal tells which slot (A: a -> b, B: b -> a) a face fills.
  std::map<std::pair<int, int>, int> index;
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.faces.size() / 2);
  auto describe = [](int i, int j) {
    return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
  };
  for (int fi = 0; fi < mesh.numFaces(); ++fi) {
    const Face& f = mesh.faces[fi];
    for (int k = 0; k < 3; ++k) {
      const int i = f[k], j = f[(k + 1) % 3], opp = f[(k + 2) % 3];
      const auto key = std::minmax(i, j);
      auto it = index.find(key);
      if (it == index.end()) {
        Edge e;
        e.a = i;
        e.b = j;
        e.faceA = fi;
        e.c = opp;
        index.emplace(key, static_cast<int>(edges.size()));
        edges.push_back(e);
        continue;
      }
      Edge& e = edges[it->second];
      if (e.faceB >= 0)
        throw std::runtime_error("mesh is not manifold: edge " + describe(i, j) +
                                 " is shared by more than two faces (face " + std::to_string(fi) + ")");
      if (!(e.a == j && e.b == i))
        throw std::runtime_error("mesh is not consistently oriented: faces " + std::to_string(e.faceA) +
                                 " and " + std::to_string(fi) + " traverse edge " + describe(i, j) +
                                 " in the same direction");
      e.faceB = fi;
      e.d = opp;
    }
  }
  for (const auto& e : edges)
    if (e.faceB < 0)
      throw std::runtime_error("mesh is not closed: edge " + describe(e.a, e.b) +
                               " belongs only to face " + std::to_string(e.faceA));
  return edges;
}

void checkClosedOriented(const Mesh& mesh) {
  const int nv = mesh.numVertices();
  if (mesh.numFaces() < 4) throw std::runtime_error("mesh has fewer than 4 faces: cannot be closed");
  std::vector<char> used(nv, 0);
  for (int fi = 0; fi < mesh.numFaces(); ++fi) {
    const Face& f = mesh.faces[fi];
    for (int k = 0; k < 3; ++k) {
      if (f[k] < 0 || f[k] >= nv)
        throw std::runtime_error("face " + std::to_string(fi) + " uses vertex index " +
                                 std::to_string(f[k]) + " out of range");
      used[f[k]] = 1;
    }
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
      throw std::runtime_error("face " + std::to_string(fi) + " repeats a vertex");
  }
  for (int i = 0; i < nv; ++i)
    if (!used[i]) throw std::runtime_error("vertex " + std::to_string(i) + " belongs to no face");
  buildEdges(mesh);  // closed, manifold, consistent
  // Outward: the divergence theorem volume (1/6) sum x0 . (x1 x x2) is positive.
  // Measured from the first vertex to limit cancellation for off-centre meshes.
  const Vec3 o = mesh.vertices[0];
  double v6 = 0;
  for (const auto& f : mesh.faces)
    v6 += (mesh.vertices[f[0]] - o).dot((mesh.vertices[f[1]] - o).cross(mesh.vertices[f[2]] - o));
  if (!(v6 > 0))
    throw std::runtime_error("mesh is oriented inward (signed volume " + std::to_string(v6 / 6) +
                             " <= 0): faces must be counter-clockwise seen from outside");
}

double meanEdgeLength(const Mesh& mesh) {
  const auto edges = buildEdges(mesh);
  double sum = 0;
  for (const auto& e : edges) sum += (mesh.vertices[e.a] - mesh.vertices[e.b]).norm();
  return sum / static_cast<double>(edges.size());
}

}  // namespace softpair::membrane
