#include "membrane/capsule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace softpair::membrane {

void CapsuleParams::validate() const {
  law.validate();
  if (!(kappa_b >= 0) || !std::isfinite(kappa_b))
    throw std::invalid_argument("CapsuleParams: kappa_b must be finite and >= 0");
  if (!(kappa_v >= 0) || !std::isfinite(kappa_v))
    throw std::invalid_argument("CapsuleParams: kappa_v must be finite and >= 0");
}

ElementError::ElementError(int element, ElementState state)
    : std::runtime_error("membrane element " + std::to_string(element) + " is " + name(state)),
      element_(element),
      state_(state) {}

Capsule::Capsule(Mesh rest, CapsuleParams params) : rest_(std::move(rest)), params_(params) {
  params_.validate();
  checkClosedOriented(rest_);
  edges_ = buildEdges(rest_);
  ref_.reserve(rest_.faces.size());
  for (int i = 0; i < rest_.numFaces(); ++i) {
    const Face& f = rest_.faces[i];
    try {
      ref_.push_back(makeReference(rest_.vertices[f[0]], rest_.vertices[f[1]], rest_.vertices[f[2]]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("rest element " + std::to_string(i) + ": " + e.what());
    }
  }
  faceNeighbours_.assign(rest_.faces.size(), {-1, -1, -1});
  std::vector<int> filled(rest_.faces.size(), 0);
  for (const auto& e : edges_) {
    faceNeighbours_[e.faceA][filled[e.faceA]++] = e.faceB;
    faceNeighbours_[e.faceB][filled[e.faceB]++] = e.faceA;
  }
  theta0_ = membrane::restAngles(rest_.vertices, edges_,
                                 params_.bending_reference == BendingReference::Flat);
  edgeRest_.reserve(edges_.size());
  for (const auto& e : edges_) edgeRest_.push_back((rest_.vertices[e.a] - rest_.vertices[e.b]).norm());
  V0_ = enclosedVolume(rest_.vertices, rest_.faces);
  A0_ = surfaceArea(rest_.vertices, rest_.faces);
  x_ = rest_.vertices;
}

std::vector<std::pair<int, ElementState>> Capsule::badElements(const std::vector<Vec3>& x) const {
  if (x.size() != rest_.vertices.size()) throw std::invalid_argument("Capsule: position array size mismatch");
  const int nf = numFaces();
  auto& n = normals_;
  n.resize(std::size_t(nf));
  if (mirror_)
    for (int i : normalFaces_) n[i] = faceNormal(x, rest_.faces[i]);
  else
    for (int i = 0; i < nf; ++i) n[i] = faceNormal(x, rest_.faces[i]);
  std::vector<std::pair<int, ElementState>> bad;
  const int nchecked = mirror_ ? int(mirror_->faces.size()) : nf;
  for (int j = 0; j < nchecked; ++j) {
    const int i = mirror_ ? mirror_->faces[j] : j;
    const Face& f = rest_.faces[i];
    const auto& nb = faceNeighbours_[i];
    const Vec3 orient = n[nb[0]] + n[nb[1]] + n[nb[2]];
    const ElementState s = classifyElement(ref_[i], x[f[0]], x[f[1]], x[f[2]], orient, &n[i]);
    if (s != ElementState::Ok) bad.emplace_back(i, s);
  }
  return bad;
}

int Capsule::checkElements(const std::vector<Vec3>& x) const {
  const auto bad = badElements(x);
  int inverted = 0;
  for (const auto& [element, state] : bad) {
    if (state == ElementState::Inverted && params_.inversion == CapsuleParams::Inversion::Count) {
      inverted += mirror_ && !mirror_->selfFace(element) ? 2 : 1;  // a checked element stands for its twin too
      continue;
    }
    throw ElementError(element, state);
  }
  return inverted;
}

CapsuleEnergies Capsule::addForces(const std::vector<Vec3>& x, std::vector<Vec3>& f) const {
  if (f.size() != x.size()) throw std::invalid_argument("Capsule::addForces: force array size mismatch");
  inverted_ = checkElements(x);
  if (mirror_) return addMirroredForces(x, f);
  CapsuleEnergies E;
  const ElasticLaw& law = params_.law;
  for (int i = 0; i < numFaces(); ++i) {
    const Face& fc = rest_.faces[i];
    const auto r = elementForces(law, ref_[i], x[fc[0]], x[fc[1]], x[fc[2]]);
    for (int k = 0; k < 3; ++k) f[fc[k]] += r.force[k];
    E.elastic += r.energy;
  }
  if (params_.kappa_b > 0) E.bending = addBendingForces(x, edges_, theta0_, params_.kappa_b, f);
  if (params_.kappa_v > 0) E.volume = addVolumePenaltyForces(x, rest_.faces, V0_, params_.kappa_v, f);
  return E;
}

void Capsule::setMirror(std::optional<MeshMirror> m) {
  if (m && (m->vertexTwin.size() != rest_.vertices.size() || m->faceTwin.size() != rest_.faces.size() ||
            m->edgeTwin.size() != edges_.size()))
    throw std::invalid_argument("Capsule::setMirror: the mirror is of another mesh");
  mirror_ = std::move(m);
  normalFaces_.clear();
  if (mirror_) {
    std::vector<char> want(rest_.faces.size(), 0);
    for (int i : mirror_->faces) {
      want[i] = 1;
      for (int j : faceNeighbours_[i]) want[j] = 1;
    }
    for (int i = 0; i < int(want.size()); ++i)
      if (want[i]) normalFaces_.push_back(i);
  }
}

// A representative element's force F_k on its vertex v_k counts for v_k, and
// (unless the element is its own twin) its twin's force R F_k counts for
// twin(v_k); only kept vertices accumulate. A vertex on the plane is its own
// twin and so takes both shares, as it touches both elements.
CapsuleEnergies Capsule::addMirroredForces(const std::vector<Vec3>& x, std::vector<Vec3>& f) const {
  const MeshMirror& m = *mirror_;
  CapsuleEnergies E;
  auto add = [&](int v, const Vec3& F, bool self) {
    if (m.kept[v]) f[v] += F;
    if (!self) {
      const int u = m.vertexTwin[v];
      if (m.kept[u]) f[u] += m.reflectVector(F);
    }
  };
  for (int i : m.faces) {
    const Face& fc = rest_.faces[i];
    const auto r = elementForces(params_.law, ref_[i], x[fc[0]], x[fc[1]], x[fc[2]]);
    const bool self = m.selfFace(i);
    for (int k = 0; k < 3; ++k) add(fc[k], r.force[k], self);
    E.elastic += self ? r.energy : 2 * r.energy;
  }
  if (params_.kappa_b > 0) {
    Vec3 fe[4];
    for (int i : m.edges) {
      const Edge& e = edges_[i];
      const double Ee = edgeBendingForces(x, e, theta0_[i], params_.kappa_b, fe);
      const bool self = m.selfEdge(i);
      add(e.a, fe[0], self);
      add(e.b, fe[1], self);
      add(e.c, fe[2], self);
      add(e.d, fe[3], self);
      E.bending += self ? Ee : 2 * Ee;
    }
  }
  if (params_.kappa_v > 0) E.volume = addVolumePenaltyForces(x, rest_.faces, V0_, params_.kappa_v, f);
  for (std::size_t v = 0; v < f.size(); ++v)
    if (!m.kept[v]) f[v] = m.reflectVector(f[m.vertexTwin[v]]);
  return E;
}

CapsuleEnergies Capsule::energies(const std::vector<Vec3>& x) const {
  if (x.size() != rest_.vertices.size()) throw std::invalid_argument("Capsule: position array size mismatch");
  CapsuleEnergies E;
  for (int i = 0; i < numFaces(); ++i) {
    const Face& fc = rest_.faces[i];
    E.elastic += elementEnergy(params_.law, ref_[i], x[fc[0]], x[fc[1]], x[fc[2]]);
  }
  if (params_.kappa_b > 0) E.bending = bendingEnergy(x, edges_, theta0_, params_.kappa_b);
  if (params_.kappa_v > 0) E.volume = volumePenaltyEnergy(x, rest_.faces, V0_, params_.kappa_v);
  return E;
}

CapsuleDiagnostics Capsule::diagnostics(const std::vector<Vec3>& x) const {
  CapsuleDiagnostics d;
  const auto m = volumeMoments(x, rest_.faces);
  d.volume = m.volume;
  d.centroid = m.centroid;
  d.inertia = m.inertia;
  d.ellipsoid = equivalentEllipsoid(m);
  d.area = surfaceArea(x, rest_.faces);
  d.volumeRest = V0_;
  d.areaRest = A0_;
  d.minI2 = std::numeric_limits<double>::infinity();
  d.maxI2 = -d.minI2;
  d.maxI1 = -d.minI2;
  for (int i = 0; i < numFaces(); ++i) {
    const Face& fc = rest_.faces[i];
    const auto inv = strainInvariants(ref_[i], x[fc[0]], x[fc[1]], x[fc[2]]);
    d.minI2 = std::min(d.minI2, inv.I2);
    d.maxI2 = std::max(d.maxI2, inv.I2);
    d.maxI1 = std::max(d.maxI1, inv.I1);
  }
  d.minEdgeStretch = std::numeric_limits<double>::infinity();
  d.maxEdgeStretch = 0;
  for (size_t i = 0; i < edges_.size(); ++i) {
    const double s = (x[edges_[i].a] - x[edges_[i].b]).norm() / edgeRest_[i];
    d.minEdgeStretch = std::min(d.minEdgeStretch, s);
    d.maxEdgeStretch = std::max(d.maxEdgeStretch, s);
  }
  d.energy = energies(x);
  return d;
}

}  // namespace softpair::membrane
