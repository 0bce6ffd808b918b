#include "run/capsule_flow.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace softpair::run {

CapsuleFlow::CapsuleFlow(std::unique_ptr<lattice::Fluid> fluid, std::vector<membrane::Capsule> capsules,
                         const CapsuleFlowParams& params)
    : fluid_(std::move(fluid)), capsules_(std::move(capsules)), params_(params), ib_(fluid_->box(), params.kernel) {
  if (!capsules_.empty() && !fluid_->params().force_field)
    throw std::invalid_argument("capsule flow needs a fluid with a force field");
  if (capsules_.size() > 1) params_.repulsion.validate();
  if (params_.wall_repulsion) {
    params_.wall.validate();
    const auto& b = fluid_->box();
    std::array<std::array<bool, 2>, 3> walled{};
    for (int a = 0; a < 3; ++a)
      for (int side = boundary::Low; side <= boundary::High; ++side)
        walled[a][side] = b.kind(a, side) == boundary::FaceKind::BounceBack;
    walls_ = membrane::latticeWalls(walled, b.nodes);
  }
  if (!params_.capsule_force.empty()) {
    if (params_.capsule_force.size() != capsules_.size())
      throw std::invalid_argument("capsule_force: one force per capsule needed, got " +
                                  std::to_string(params_.capsule_force.size()) + " for " +
                                  std::to_string(capsules_.size()) + " capsules");
    // Without the counter-force the box would gain momentum without bound.
    const lattice::Vec3 want = counterForceDensity(params_.capsule_force, fluid_->box());
    const auto& have = fluid_->params().body_force;
    double scale = 0;
    for (int a = 0; a < 3; ++a) scale = std::max(scale, std::fabs(want[a]));
    for (int a = 0; a < 3; ++a)
      if (std::fabs(have[a] - want[a]) > 1e-12 * scale)
        throw std::invalid_argument("capsule_force: the fluid's body force must be the counter-force " +
                                    std::to_string(want[a]) + " along " + boundary::axisName(a) +
                                    " (run::counterForceDensity), got " + std::to_string(have[a]));
    externalForce_.resize(capsules_.size());
    for (std::size_t c = 0; c < capsules_.size(); ++c) {
      const auto& m = capsules_[c].restMesh();
      std::vector<double> area(m.vertices.size(), 0.0);
      double total = 0;
      for (const auto& f : m.faces) {
        const double A = 0.5 * membrane::faceNormal(m.vertices, f).norm();
        for (int i : f) area[i] += A / 3;
        total += A;
      }
      const auto& F = params_.capsule_force[c];
      externalForce_[c].resize(area.size());
      for (std::size_t v = 0; v < area.size(); ++v)
        externalForce_[c][v] = membrane::Vec3(F[0], F[1], F[2]) * (area[v] / total);
    }
  }
  kept_.resize(capsules_.size());
  fold_.resize(capsules_.size());
  if (params_.mirror_meshes) {
    const auto& b = fluid_->box();
    for (std::size_t c = 0; c < capsules_.size(); ++c) {
      auto& cap = capsules_[c];
      const auto& x = cap.positions();
      membrane::Vec3 lo = x[0], hi = x[0];
      for (const auto& p : x) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const double tol = 1e-9 * std::max(1.0, (hi - lo).maxCoeff());
      for (int a = 0; a < 3 && !cap.mirror(); ++a)
        for (int side = boundary::Low; side <= boundary::High && !cap.mirror(); ++side) {
          if (b.kind(a, side) != boundary::FaceKind::Symmetry) continue;
          const double plane = side == boundary::Low ? -0.5 : double(b.nodes[a]) - 0.5;
          if (std::fabs(0.5 * (lo[a] + hi[a]) - plane) > tol) continue;
          cap.setMirror(membrane::findMirror(x, cap.restMesh().faces, cap.edges(), a, plane,
                                             side == boundary::Low ? 1 : -1, tol));
        }
      if (const auto* m = cap.mirror()) {
        m->symmetrise(cap.positions());
        for (int v = 0; v < cap.numVertices(); ++v)
          if (m->kept[v]) {
            kept_[c].push_back(v);
            fold_[c].push_back(m->vertexTwin[v] != v);
          }
      }
    }
  }
  energies_.resize(capsules_.size());
  resetInversions();
  meanVelocity_.assign(capsules_.size(), coupling::Vec3{0, 0, 0});
  forces_.resize(capsules_.size());
}

namespace {
double secondsSince(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}
}  // namespace

lattice::Vec3 counterForceDensity(const std::vector<coupling::Vec3>& capsule_force, const boundary::Box& box) {
  lattice::Vec3 g{0, 0, 0};
  const double nodes = double(box.nodes[0]) * double(box.nodes[1]) * double(box.nodes[2]);
  for (const auto& F : capsule_force)
    for (int a = 0; a < 3; ++a) g[a] -= F[a] / nodes;
  return g;
}

std::vector<std::vector<membrane::Vec3>> CapsuleFlow::positions() const {
  std::vector<std::vector<membrane::Vec3>> x;
  for (const auto& c : capsules_) x.push_back(c.positions());
  return x;
}

void CapsuleFlow::setPositions(const std::vector<std::vector<membrane::Vec3>>& x) {
  if (x.size() != capsules_.size()) throw std::invalid_argument("setPositions: capsule count mismatch");
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (x[c].size() != capsules_[c].positions().size()) throw std::invalid_argument("setPositions: mesh size mismatch");
    capsules_[c].positions() = x[c];
    if (const auto* m = capsules_[c].mirror()) m->symmetrise(capsules_[c].positions());
  }
}

// Repulsion acts below the cut-off only: skip the neighbour search unless two
// capsules' bounding boxes, grown by the cut-off, overlap (periodic images
// included).
bool CapsuleFlow::capsulesMayTouch() const {
  const double dc = params_.repulsion.cutoff;
  std::vector<membrane::Vec3> lo, hi;
  for (const auto& cap : capsules_) {
    membrane::Vec3 a = cap.positions()[0], b = a;
    for (const auto& x : cap.positions()) {
      a = a.cwiseMin(x);
      b = b.cwiseMax(x);
    }
    lo.push_back(a);
    hi.push_back(b);
  }
  for (std::size_t i = 0; i < capsules_.size(); ++i)
    for (std::size_t j = i + 1; j < capsules_.size(); ++j) {
      bool overlap = true;
      for (int d = 0; d < 3 && overlap; ++d) {
        const double P = params_.repulsion.period[d];
        bool near = false;
        for (int s = (P > 0 ? -1 : 0); s <= (P > 0 ? 1 : 0); ++s)
          if (lo[i][d] - dc <= hi[j][d] + s * P && lo[j][d] + s * P <= hi[i][d] + dc) near = true;
        if (P > 0 && (hi[i][d] - lo[i][d] + dc >= P || hi[j][d] - lo[j][d] + dc >= P)) near = true;
        overlap = near;
      }
      if (overlap) return true;
    }
  return false;
}

void CapsuleFlow::step() {
  auto clock = std::chrono::steady_clock::now();
  // 1. membrane forces at X(t), capsules in parallel (each on its own: the
  // same bits for any thread count); the first failure in capsule order wins.
  const long nc = long(capsules_.size());
  std::vector<std::string> failure(capsules_.size());
#pragma omp parallel for schedule(static, 1)
  for (long c = 0; c < nc; ++c) {
    auto& f = forces_[c];
    f.assign(capsules_[c].numVertices(), membrane::Vec3::Zero());
    try {
      energies_[c] = capsules_[c].addForces(f);
      if (!walls_.empty()) membrane::addWallRepulsion(capsules_[c].positions(), walls_, params_.wall, f);
      if (!externalForce_.empty())
        for (std::size_t v = 0; v < f.size(); ++v) f[v] += externalForce_[c][v];
    } catch (const membrane::ElementError& e) {
      failure[c] = "capsule " + std::to_string(c) + ": element " + std::to_string(e.element()) + " is " +
                   (e.state() == membrane::ElementState::Inverted ? "inverted" : "degenerate") + " at step " +
                   std::to_string(time());
    } catch (const std::runtime_error& e) {  // wall repulsion: a vertex behind a wall
      failure[c] = "capsule " + std::to_string(c) + ": " + e.what() + " at step " + std::to_string(time());
    }
  }
  for (const auto& msg : failure)
    if (!msg.empty()) throw SimulationFailure(msg);
  for (std::size_t c = 0; c < capsules_.size(); ++c)
    if (const int n = capsules_[c].invertedElements(); n > 0) {
      inversions_[c].most = std::max(inversions_[c].most, n);
      ++inversions_[c].steps;
    }
  if (capsules_.size() > 1 && capsulesMayTouch()) {
    membrane::NodeSet nodes;
    for (std::size_t c = 0; c < capsules_.size(); ++c)
      for (const auto& x : capsules_[c].positions()) {
        nodes.x.push_back(x);
        nodes.owner.push_back(int(c));
      }
    std::vector<membrane::Vec3> fr(nodes.x.size(), membrane::Vec3::Zero());
    membrane::addRepulsionForces(nodes, params_.repulsion, fr);
    std::size_t k = 0;
    for (std::size_t c = 0; c < capsules_.size(); ++c)
      for (auto& f : forces_[c]) f += fr[k++];
  }
  times_.membrane += secondsSince(clock);
  // 2. spread: only the boxes written last step need clearing
  if (!field_clean_ && !capsules_.empty()) {
    fluid_->clearForceField();
    field_clean_ = true;
  }
  for (const auto& b : written_) fluid_->clearForceBox(b.lo, b.size);
  written_.assign(capsules_.size(), coupling::NodeBox{});
  dropped_ = {0, 0, 0};
  // Each capsule's force density is summed into its own box buffer in
  // parallel; the buffers are then added to the field in capsule order.
  std::vector<coupling::Vec3> dropped(capsules_.size(), coupling::Vec3{0, 0, 0});
  spreadBuffers_.resize(capsules_.size());
  stencils_.resize(capsules_.size());
  coupling_.resize(capsules_.size());
#pragma omp parallel for schedule(static, 1)
  for (long c = 0; c < nc; ++c) {
    const auto& x = capsules_[c].positions();
    // A mirrored capsule couples at its kept vertices only.
    const bool half = mirrored(std::size_t(c));
    const std::size_t np = half ? kept_[c].size() : x.size();
    auto& pts = coupling_[c].points;
    auto& fs = coupling_[c].forces;
    pts.resize(np);
    fs.resize(np);
    for (std::size_t p = 0; p < np; ++p) {
      const std::size_t v = half ? std::size_t(kept_[c][p]) : p;
      const auto& f = forces_[c][v];
      if (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2])) {
        if (failure[c].empty())
          failure[c] = "capsule " + std::to_string(c) + ": non-finite membrane force at vertex " + std::to_string(v) +
                       " at step " + std::to_string(time());
        continue;
      }
      pts[p] = {x[v][0], x[v][1], x[v][2]};
      fs[p] = {f[0], f[1], f[2]};
    }
    if (!failure[c].empty()) continue;
    // The stencils at X(t) serve the interpolation after the fluid step too.
    ib_.stencils(pts, stencils_[c]);
    written_[c] = ib_.spreadToBuffer(stencils_[c], fs, spreadBuffers_[c], dropped[c], half ? &fold_[c] : nullptr);
  }
  for (const auto& msg : failure)
    if (!msg.empty()) throw SimulationFailure(msg);
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    fluid_->addForceBox(written_[c].lo, written_[c].size, spreadBuffers_[c]);
    for (int a = 0; a < 3; ++a) dropped_[a] += dropped[c][a];
  }
  times_.spread += secondsSince(clock);
  // 3. collide and stream
  fluid_->step();
  times_.fluid += secondsSince(clock);
  // 4.-5. interpolate at X(t), advect. With several capsules they run in
  // parallel, one per thread (the interpolation's own loops then run on that
  // thread); a single capsule uses the interpolation's parallel loops. (An
  // inactive outer region would make those loops nested teams, which libgomp
  // creates anew each time: 20x slower.)
  interpScratch_.resize(capsules_.size());
  auto advect = [&](long c) {
    auto& x = capsules_[c].positions();
    auto& vel = coupling_[c].velocities;
    ib_.interpolate(*fluid_, stencils_[c], vel, interpScratch_[c], &written_[c]);  // at X(t), as spread
    const bool half = mirrored(std::size_t(c));
    for (std::size_t p = 0; p < vel.size(); ++p) {
      const std::size_t v = half ? std::size_t(kept_[c][p]) : p;
      const auto& u = vel[p];
      const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (!(speed <= params_.max_vertex_step)) {
        if (failure[c].empty())
          failure[c] = "capsule " + std::to_string(c) + ": vertex " + std::to_string(v) + " moved " +
                       std::to_string(speed) + " lattice spacings in one step at step " + std::to_string(time()) +
                       " (limit " + std::to_string(params_.max_vertex_step) + ")";
        continue;
      }
      x[v] += membrane::Vec3(u[0], u[1], u[2]);
      // A vertex beyond a wall has left the fluid (walls at -1/2 and n - 1/2);
      // one beyond a symmetry face is on the mirror half of a whole mesh.
      const auto& box = fluid_->box();
      for (int a = 0; a < 3; ++a) {
        const bool beyond_low = x[v][a] < -0.5 && box.kind(a, boundary::Low) == boundary::FaceKind::BounceBack;
        const bool beyond_high = x[v][a] > box.nodes[a] - 0.5 && box.kind(a, boundary::High) == boundary::FaceKind::BounceBack;
        if ((beyond_low || beyond_high) && failure[c].empty())
          failure[c] = "capsule " + std::to_string(c) + ": vertex " + std::to_string(v) + " crossed the " +
                       boundary::faceName(a, beyond_low ? boundary::Low : boundary::High) + " wall at step " +
                       std::to_string(time() - 1);
      }
    }
    coupling::Vec3 mean{0, 0, 0};
    for (std::size_t p = 0; p < vel.size(); ++p)
      for (int a = 0; a < 3; ++a) mean[a] += vel[p][a];
    if (half) {
      // The twins' velocities are the mirror images: their normal components
      // cancel, the others count twice.
      const auto* m = capsules_[c].mirror();
      m->symmetrise(x);
      coupling::Vec3 twins{0, 0, 0};
      for (std::size_t p = 0; p < vel.size(); ++p)
        if (fold_[c][p])
          for (int a = 0; a < 3; ++a) twins[a] += a == m->axis ? -vel[p][a] : vel[p][a];
      for (int a = 0; a < 3; ++a) mean[a] += twins[a];
    }
    for (int a = 0; a < 3; ++a) mean[a] /= double(x.size());
    meanVelocity_[c] = mean;
  };
  if (nc == 1) {
    advect(0);
  } else {
#pragma omp parallel for schedule(static, 1)
    for (long c = 0; c < nc; ++c) advect(c);
  }
  for (const auto& msg : failure)
    if (!msg.empty()) throw SimulationFailure(msg);
  times_.interpolate += secondsSince(clock);
}

}  // namespace softpair::run
