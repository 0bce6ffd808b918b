#pragma once
// Runs a scene: builds the lattice, the walls and the capsules from the
// derived values, steps the coupled system and writes the outputs:
//   OUT/series.h5       provenance attributes + /series/capsule<k> time series
//   OUT/capsule<k>.csv  the same series as text (for gnuplot)
// A run directory that already holds a series.h5 is refused (never clobbered).
#include <functional>
#include <string>

#include "scene/scene.hpp"

namespace softpair::run {

struct RunSummary {
  long steps = 0;
  double wall_seconds = 0, mlups = 0;
  std::string failure;  // empty when the run completed
};

// `progress(fraction, scene_time, mlups)` is called at every output.
RunSummary runScene(const scene::Scene& s, const scene::Derived& d, const std::string& out_dir,
                    const std::function<void(double, double, double)>& progress = {});

}  // namespace softpair::run
