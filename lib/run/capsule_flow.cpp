#include "run/capsule_flow.hpp"

#include <cmath>

namespace softpair::run {

CapsuleFlow::CapsuleFlow(std::unique_ptr<lattice::Fluid> fluid, std::vector<membrane::Capsule> capsules,
                         const CapsuleFlowParams& params)
    : fluid_(std::move(fluid)), capsules_(std::move(capsules)), params_(params), ib_(fluid_->box(), params.kernel) {
  if (!fluid_->params().force_field) throw std::invalid_argument("capsule flow needs a fluid with a force field");
  if (capsules_.size() > 1) params_.repulsion.validate();
  energies_.resize(capsules_.size());
  forces_.resize(capsules_.size());
}

void CapsuleFlow::step() {
  // 1. membrane forces at X(t)
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    auto& f = forces_[c];
    f.assign(capsules_[c].numVertices(), membrane::Vec3::Zero());
    try {
      energies_[c] = capsules_[c].addForces(f);
    } catch (const membrane::ElementError& e) {
      throw SimulationFailure("capsule " + std::to_string(c) + ": element " + std::to_string(e.element()) +
                              " is " + (e.state() == membrane::ElementState::Inverted ? "inverted" : "degenerate") +
                              " at step " + std::to_string(time()));
    }
  }
  if (capsules_.size() > 1) {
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
  // 2. spread
  fluid_->clearForceField();
  dropped_ = {0, 0, 0};
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    const auto& x = capsules_[c].positions();
    points_.resize(x.size());
    pointForces_.resize(x.size());
    for (std::size_t v = 0; v < x.size(); ++v) {
      const auto& f = forces_[c][v];
      if (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2]))
        throw SimulationFailure("capsule " + std::to_string(c) + ": non-finite membrane force at vertex " +
                                std::to_string(v) + " at step " + std::to_string(time()));
      points_[v] = {x[v][0], x[v][1], x[v][2]};
      pointForces_[v] = {f[0], f[1], f[2]};
    }
    const auto d = ib_.spread(*fluid_, points_, pointForces_);
    for (int a = 0; a < 3; ++a) dropped_[a] += d[a];
  }
  // 3. collide and stream
  fluid_->step();
  // 4.-5. interpolate at X(t), advect
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    auto& x = capsules_[c].positions();
    points_.resize(x.size());
    for (std::size_t v = 0; v < x.size(); ++v) points_[v] = {x[v][0], x[v][1], x[v][2]};
    ib_.interpolate(*fluid_, points_, velocities_);
    for (std::size_t v = 0; v < x.size(); ++v) {
      const auto& u = velocities_[v];
      const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (!(speed <= params_.max_vertex_step))
        throw SimulationFailure("capsule " + std::to_string(c) + ": vertex " + std::to_string(v) + " moved " +
                                std::to_string(speed) + " lattice spacings in one step at step " +
                                std::to_string(time()) + " (limit " + std::to_string(params_.max_vertex_step) + ")");
      x[v] += membrane::Vec3(u[0], u[1], u[2]);
    }
  }
}

}  // namespace softpair::run
