#include "run/run_record.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/hdf5_series.hpp"
#include "run/scene_run.hpp"

namespace softpair::run {

RunRecord loadRunRecord(const std::string& dir) {
  namespace fs = std::filesystem;
  RunRecord r;
  r.dir = dir;
  r.name = fs::path(dir).lexically_normal().filename().string();
  if (r.name.empty()) r.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  const std::string h5 = dir + "/series.h5";
  if (!fs::exists(h5)) throw std::runtime_error(dir + ": no series.h5 (not a run directory?)");
  r.scene = scene::loadScene(sceneCopyPath(dir), readOverrides(dir));
  r.derived = scene::derive(r.scene);
  const auto file = io::Hdf5File::openReadOnly(h5);
  r.git_commit = file.stringAttribute("git_commit");
  r.build = file.stringAttribute("build");
  r.threads = file.numberAttribute("threads");
  if (file.hasAttribute("wall_seconds"))
    r.wall_seconds = file.numberAttribute(file.hasAttribute("wall_seconds_total") ? "wall_seconds_total" : "wall_seconds");
  if (file.hasAttribute("steps_done")) r.steps = long(file.numberAttribute("steps_done"));
  if (file.hasAttribute("failure")) r.failure = file.stringAttribute("failure");
  for (std::size_t k = 0; k < r.scene.capsules.size(); ++k)
    r.capsules.push_back(io::readSeries(file, "capsule" + std::to_string(k)));
  return r;
}

}  // namespace softpair::run
