#include "run/run_record.hpp"

#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "io/hdf5_series.hpp"
#include "io/json.hpp"
#include "lattice/fluid.hpp"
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
  // What the run used, where it recorded it (see the header).
  if (file.hasAttribute("tau")) r.scene.fluid.tau = file.numberAttribute("tau");
  if (file.hasAttribute("mach")) r.derived.mach = file.numberAttribute("mach");
  for (int a = 0; a < 3; ++a)
    if (const std::string key = std::string("nodes_") + "xyz"[a]; file.hasAttribute(key))
      r.derived.nodes[a] = long(file.numberAttribute(key));
  r.derived.lattice = r.derived.nodes;  // runs before the half box simulated the whole box
  for (int a = 0; a < 3; ++a)
    if (const std::string key = std::string("lattice_") + "xyz"[a]; file.hasAttribute(key))
      r.derived.lattice[a] = long(file.numberAttribute(key));
  r.git_commit = file.stringAttribute("git_commit");
  std::stringstream commits(file.hasAttribute("git_commits") ? file.stringAttribute("git_commits") : r.git_commit);
  for (std::string c; std::getline(commits, c);)
    if (!c.empty()) r.git_commits.push_back(c);
  r.status = runStatus(dir);
  if (file.hasAttribute("output_seconds")) r.output_seconds = file.numberAttribute("output_seconds");
  if (file.hasAttribute("checkpoint_seconds")) r.checkpoint_seconds = file.numberAttribute("checkpoint_seconds");
  r.build = file.stringAttribute("build");
  r.threads = file.numberAttribute("threads");
  if (file.hasAttribute("wall_seconds"))
    r.wall_seconds = file.numberAttribute(file.hasAttribute("wall_seconds_total") ? "wall_seconds_total" : "wall_seconds");
  if (file.hasAttribute("steps_done")) r.steps = long(file.numberAttribute("steps_done"));
  if (file.hasAttribute("failure")) r.failure = file.stringAttribute("failure");
  if (file.hasAttribute("stop_reason")) r.stop_reason = file.stringAttribute("stop_reason");
  if (file.hasAttribute("stopped_at_time")) r.stopped_at_time = file.numberAttribute("stopped_at_time");
  for (std::size_t k = 0; k < r.scene.capsules.size(); ++k)
    r.capsules.push_back(io::readSeries(file, "capsule" + std::to_string(k)));
  return r;
}

std::string runStatus(const std::string& dir, std::string* failure) {
  namespace fs = std::filesystem;
  const std::string h5 = dir + "/series.h5";
  if (!fs::exists(h5)) return "missing";
  std::optional<io::Hdf5File> opened;
  try {
    opened.emplace(io::Hdf5File::openReadOnly(h5));
  } catch (const std::exception&) {
    // A kill inside an HDF5 write can leave series.h5 unreadable; the
    // checkpoint holds its copy, and a resume restores it (io/checkpoint.hpp).
    if (fs::exists(checkpointPath(dir))) return "interrupted";
    throw;
  }
  const auto& file = *opened;
  const bool failed = file.hasAttribute("failure");
  if (failure) *failure = failed ? file.stringAttribute("failure") : "";
  if (file.hasAttribute("status")) return file.stringAttribute("status");
  if (fs::exists(dir + "/done")) return "finished";  // runs made by the Makefiles before the sweep
  return failed ? "failed" : "interrupted";
}

std::string provenanceJson(const RunRecord& r) {
  const auto& s = r.scene;
  std::ostringstream o;
  o << "\"a\": " << io::jsonNumber(s.a) << ", \"faces\": " << s.capsules.at(0).faces << ", \"nodes\": ["
    << r.derived.nodes[0] << ", " << r.derived.nodes[1] << ", " << r.derived.nodes[2] << "]"
    << ", \"tau\": " << io::jsonNumber(s.fluid.tau) << ", \"collision\": " << io::jsonString(lattice::name(s.fluid.collision))
    << ", \"precision\": " << io::jsonString(lattice::name(s.fluid.precision))
    << ", \"mach\": " << io::jsonNumber(r.derived.mach) << ", \"steps\": " << r.steps
    << ", \"threads\": " << io::jsonNumber(r.threads) << ", \"wall_seconds\": " << io::jsonNumber(r.wall_seconds)
    << ", \"git_commit\": " << io::jsonString(r.git_commit) << ", \"build\": " << io::jsonString(r.build);
  return o.str();
}

const std::vector<double>& seriesColumn(const RunRecord& r, std::size_t k, const std::string& name) {
  if (k >= r.capsules.size()) throw std::runtime_error(r.dir + ": no series for capsule " + std::to_string(k));
  const auto it = r.capsules[k].find(name);
  if (it == r.capsules[k].end()) throw std::runtime_error(r.dir + ": capsule series lacks column " + name);
  return it->second;
}

}  // namespace softpair::run
