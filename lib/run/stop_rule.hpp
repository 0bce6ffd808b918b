#pragma once
// When a run has done its job (scene [run] stop_when): evaluated after each
// output on the series so far, it ends the run early through the normal end
// path (final outputs and checkpoint, status finished, the reason in
// series.h5). Model no more than a scene needs: a migration run ends once the
// capsules have settled laterally, with the scene's run length as the bound.
// A rule only reads the outputs, so the series up to the stop is the same
// bits as an unstopped run's.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "analysis/migration.hpp"
#include "analysis/pair_trajectory.hpp"
#include "scene/scene.hpp"

namespace softpair::run {

class StopRule {
 public:
  virtual ~StopRule() = default;
  // One output: scene time and each capsule's centroid in units of a from the
  // box centre (the series' x, y, z). Returns the reason once decided, else "".
  virtual std::string afterOutput(double time, const std::vector<std::array<double, 3>>& centroids) = 0;
};

// Every capsule at a lateral equilibrium (analysis::findEquilibrium) in the
// cross-section (y, z), scaled by the duct's half-width w.
class LateralEquilibriumRule final : public StopRule {
 public:
  // criterion.max_speed in w per advection time; w_over_a = w / a.
  LateralEquilibriumRule(std::size_t capsules, const analysis::EquilibriumCriterion& criterion, double w_over_a);
  std::string afterOutput(double time, const std::vector<std::array<double, 3>>& centroids) override;

 private:
  std::vector<analysis::CrossSectionTrajectory> tracks_;
  analysis::EquilibriumCriterion criterion_;
  double w_over_a_;
};

// A capsule pair's trajectory type decided (analysis::classifyPair while
// running): scattered, or a capture that has settled. Partially stable
// pairs run to the scene's length. The leading capsule is the one farther
// downstream (larger x) at the first output.
class PairDecidedRule final : public StopRule {
 public:
  explicit PairDecidedRule(const analysis::PairCriteria& criteria);
  std::string afterOutput(double time, const std::vector<std::array<double, 3>>& centroids) override;

 private:
  analysis::PairSeries series_;
  analysis::PairCriteria criteria_;
  int lead_ = -1;
};

// The classifier's criteria of a pair_decided scene (the analysis uses the
// same, from the run's recorded scene).
analysis::PairCriteria pairCriteria(const scene::Scene& s);

// The scene's rule, or null for stop_when = "never".
std::unique_ptr<StopRule> makeStopRule(const scene::Scene& s, const scene::Derived& d);

}  // namespace softpair::run
