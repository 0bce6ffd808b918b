#include "run/stop_rule.hpp"

#include <cstdio>
#include <stdexcept>

namespace softpair::run {

LateralEquilibriumRule::LateralEquilibriumRule(std::size_t capsules, const analysis::EquilibriumCriterion& criterion,
                                               double w_over_a)
    : tracks_(capsules), criterion_(criterion), w_over_a_(w_over_a) {
  criterion_.validate();
  if (!(w_over_a > 0)) throw std::invalid_argument("LateralEquilibriumRule: w/a must be > 0");
}

std::string LateralEquilibriumRule::afterOutput(double time, const std::vector<std::array<double, 3>>& centroids) {
  if (centroids.size() != tracks_.size()) throw std::invalid_argument("LateralEquilibriumRule: capsule count changed");
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    tracks_[k].t.push_back(time);
    tracks_[k].y.push_back(centroids[k][1] / w_over_a_);
    tracks_[k].z.push_back(centroids[k][2] / w_over_a_);
  }
  if (tracks_.empty() || tracks_[0].t.size() < 3) return "";
  std::string reason = "lateral equilibrium:";
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const auto e = analysis::findEquilibrium(tracks_[k], criterion_);
    if (!e.reached) return "";
    char buf[160];
    std::snprintf(buf, sizeof buf, " capsule %zu settled from t = %.6g at (y, z)/w = (%.5f, %.5f), %s", k, e.t_reached,
                  e.y, e.z, analysis::name(e.type));
    reason += buf;
  }
  return reason;
}

PairDecidedRule::PairDecidedRule(const analysis::PairCriteria& criteria) : criteria_(criteria) { criteria_.validate(); }

std::string PairDecidedRule::afterOutput(double time, const std::vector<std::array<double, 3>>& centroids) {
  if (centroids.size() != 2) throw std::invalid_argument("PairDecidedRule: needs two capsules");
  if (lead_ < 0) {
    if (centroids[0][0] == centroids[1][0]) throw std::invalid_argument("PairDecidedRule: the capsules start at the same x");
    lead_ = centroids[0][0] > centroids[1][0] ? 0 : 1;
  }
  const auto& lead = centroids[std::size_t(lead_)];
  const auto& lag = centroids[std::size_t(1 - lead_)];
  series_.t.push_back(time);
  series_.x_lead_a.push_back(lead[0]);
  series_.x_lag_a.push_back(lag[0]);
  series_.z_lead_h.push_back(lead[2] / criteria_.h_over_a);
  series_.z_lag_h.push_back(lag[2] / criteria_.h_over_a);
  if (series_.t.size() < 2) return "";
  const auto c = analysis::classifyPair(series_, criteria_, false);
  if (!c.decided) return "";
  std::string reason = std::string("pair decided: ") + analysis::name(c.type);
  if (c.stability != analysis::PairStability::None) reason += std::string(", ") + analysis::name(c.stability);
  return reason + " (" + c.reason + ")";
}

analysis::PairCriteria pairCriteria(const scene::Scene& s) {
  analysis::PairCriteria c;
  c.box_length_a = s.box[0];
  c.h_over_a = 0.5 * s.box[2];
  c.scatter_distance_a = s.stop_scatter_distance;
  c.interaction_range_h = s.interaction_range_h;
  c.settle_window = s.stop_window;
  c.settle_speed_a = s.stop_speed;
  return c;
}

std::unique_ptr<StopRule> makeStopRule(const scene::Scene& s, const scene::Derived& d) {
  if (s.stop_when == scene::StopWhen::Never) return nullptr;
  if (s.stop_when == scene::StopWhen::PairDecided) return std::make_unique<PairDecidedRule>(pairCriteria(s));
  analysis::EquilibriumCriterion c;
  c.window = s.stop_window;
  // the scene gives the speed in a per advection time; the analysis works in w
  const double w_over_a = 0.5 * double(d.nodes[1]) / s.a;
  c.max_speed = s.stop_speed / w_over_a;
  return std::make_unique<LateralEquilibriumRule>(s.capsules.size(), c, w_over_a);
}

}  // namespace softpair::run
