#pragma once
// Reads back a finished (or interrupted) run directory written by runScene:
// the scene with its overrides, the provenance attributes and every capsule's
// series. Post-processing (figures, checks) starts from here.
#include <map>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace softpair::run {

struct RunRecord {
  std::string dir, name;  // name: the directory's last component
  scene::Scene scene;
  scene::Derived derived;
  std::string git_commit, build, failure;  // failure: empty unless the run stopped on one
  double threads = 0, wall_seconds = 0;    // wall_seconds: all invocations together
  long steps = 0;
  std::vector<std::map<std::string, std::vector<double>>> capsules;  // columns of /series/capsule<k>
};

// Throws naming the directory and what is missing or unreadable.
RunRecord loadRunRecord(const std::string& dir);

}  // namespace softpair::run
