#include "run/scene_run.hpp"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "analysis/duct_flow.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_series.hpp"
#include "io/snapshots.hpp"
#include "membrane/mesh.hpp"
#include "membrane/volume.hpp"
#include "run/capsule_flow.hpp"
#include "run/run_record.hpp"
#include "run/stop_rule.hpp"
#include "run/version.hpp"

namespace softpair::run {

namespace {

const std::vector<std::string> kColumns = {"step",      "time",      "x",          "y",          "z",
                                           "vx_lu",     "vy_lu",     "vz_lu",      "D",          "inclination_deg",
                                           "area_rel",  "volume_rel", "E_elastic", "E_bending", "D_profile"};

constexpr double kMachHardLimit = 0.35;  // during a run (the scene check refuses a nominal Ma > 0.3)

}  // namespace

std::string sceneCopyPath(const std::string& out_dir) { return (std::filesystem::path(out_dir) / "scene.toml").string(); }
std::string overridesPath(const std::string& out_dir) { return (std::filesystem::path(out_dir) / "overrides.txt").string(); }
std::string checkpointPath(const std::string& out_dir) { return (std::filesystem::path(out_dir) / "checkpoint.bin").string(); }

std::vector<std::string> readOverrides(const std::string& out_dir) {
  std::ifstream in(overridesPath(out_dir));
  if (!in) throw std::runtime_error("no " + overridesPath(out_dir) + ": not a run directory");
  std::vector<std::string> o;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) o.push_back(line);
  return o;
}

std::uint64_t sceneHash(const std::string& source, const std::vector<std::string>& overrides) {
  std::string joined = source;
  for (const auto& o : overrides) joined += "\n--set " + o;
  return io::fnv1a(joined);
}

void extendRun(const std::string& out_dir, double new_end) {
  namespace fs = std::filesystem;
  const std::string why = "cannot extend " + out_dir + ": ";
  std::string failure;
  const std::string status = runStatus(out_dir, &failure);
  if (status == "missing") throw std::runtime_error(why + "no series.h5 (not a run directory, or never started)");
  if (!failure.empty()) throw std::runtime_error(why + "it failed (" + failure + ")");
  if (status == "finished")
    throw std::runtime_error(why + "it has finished, and a finished run keeps no checkpoint; run it again with the longer bound");
  if (!fs::exists(checkpointPath(out_dir))) throw std::runtime_error(why + "no checkpoint");
  const std::string source_path = sceneCopyPath(out_dir);
  const auto old_overrides = readOverrides(out_dir);
  const scene::Scene old_scene = scene::loadScene(source_path, old_overrides);
  if (old_scene.run_steps > 0) throw std::runtime_error(why + "its length is set by run.steps");
  const std::string unit = old_scene.kind == scene::Kind::Shear ? "strain" : "advection_times";
  if (!(new_end > old_scene.run_length))
    throw std::runtime_error(why + "the new end " + std::to_string(new_end) + " is not beyond run." + unit + " = " +
                             std::to_string(old_scene.run_length));
  auto new_overrides = old_overrides;
  char value[64];
  std::snprintf(value, sizeof value, "%.17g", new_end);
  new_overrides.push_back("run." + unit + "=" + value);
  const scene::Scene new_scene = scene::loadScene(source_path, new_overrides);  // refuses a bad value, naming it
  const auto d_old = scene::derive(old_scene), d_new = scene::derive(new_scene);
  if (d_new.output_steps != d_old.output_steps || d_new.snapshot_outputs != d_old.snapshot_outputs)
    throw std::runtime_error(why + "its output cadence follows its length; give run.output_every (and run.snapshot_every) explicitly");
  const std::string source = old_scene.source;
  io::rekeyCheckpoint(checkpointPath(out_dir), sceneHash(source, old_overrides), sceneHash(source, new_overrides));
  std::string text;
  for (const auto& o : new_overrides) text += o + "\n";
  io::writeFileAtomically(overridesPath(out_dir), text);
}

RunSummary runScene(const scene::Scene& s, const scene::Derived& d, const std::string& out_dir,
                    const RunOptions& options, const std::function<void(double, double, double)>& progress) {
  namespace fs = std::filesystem;
  const std::uint64_t scene_hash = sceneHash(s.source, options.overrides);
  const std::string h5path = (fs::path(out_dir) / "series.h5").string();
  // A finished run (its full length, or stopped once decided) is never carried on.
  if (options.resume && runStatus(out_dir) == "finished") {
    RunSummary done;
    done.already_finished = true;
    const auto f = io::Hdf5File::openReadOnly(h5path);
    if (f.hasAttribute("steps_done")) done.steps = long(f.numberAttribute("steps_done"));
    if (f.hasAttribute("stop_reason")) done.stop_reason = f.stringAttribute("stop_reason");
    return done;
  }
  const auto interrupted = [&] { return options.interrupt && *options.interrupt; };
  if (!options.resume) {
    if (fs::exists(h5path)) throw std::runtime_error(h5path + " exists; refusing to overwrite an earlier run (use --resume or another --out)");
    fs::create_directories(out_dir);
    std::ofstream(sceneCopyPath(out_dir)) << s.source;
    std::ofstream ov(overridesPath(out_dir));
    for (const auto& o : options.overrides) ov << o << "\n";
  }
  const boundary::Box box = scene::latticeBox(s, d);
  auto fp = s.fluid;
  fp.force_field = !s.capsules.empty();
  if (s.kind == scene::Kind::Duct) fp.body_force = {d.body_force, 0, 0};
  auto fluid = lattice::Fluid::create(box, fp);
  const double cx = d.centre[0], cy = d.centre[1], cz = d.centre[2];
  if (s.kind == scene::Kind::Shear) {
    fluid->initialise([&](long, long, long z, double& rho, lattice::Vec3& u) {
      rho = 1;
      u = {d.gamma_dot * (z - cz), 0, 0};
    });
  } else {
    const double h = 0.5 * d.nodes[2], w = 0.5 * d.nodes[1];
    fluid->initialise([&](long, long y, long z, double& rho, lattice::Vec3& u) {
      rho = 1;
      const double sz = z - cz, sy = y - cy;  // start from the steady duct flow
      const double ux = analysis::ductVelocityYZ(sy, sz, w, h, d.body_force, d.nu);
      u = {ux, 0, 0};
    });
  }
  std::vector<membrane::Capsule> caps;
  for (std::size_t k = 0; k < s.capsules.size(); ++k) {
    const auto& c = s.capsules[k];
    membrane::CapsuleParams cp;
    cp.law = c.law == membrane::LawKind::NeoHookean ? membrane::ElasticLaw::neoHookean(d.kappa_s[k])
                                                    : membrane::ElasticLaw::skalak(d.kappa_s[k], c.kappa_alpha * d.kappa_s[k]);
    cp.kappa_b = d.kappa_b[k];
    cp.kappa_v = d.kappa_v[k];
    if (s.count_inverted_elements) cp.inversion = membrane::CapsuleParams::Inversion::Count;
    int level = 0;
    while (20 * (1 << (2 * level)) < c.faces) ++level;
    const membrane::Vec3 centre(cx + c.position[0] * s.a, cy + c.position[1] * s.a,
                                cz + c.position[2] * s.a);
    // kappa_s and kappa_b above come from the nominal a; only the mesh shrinks.
    caps.emplace_back(membrane::icosphere(level, s.meshRadius(), centre), cp);
  }
  CapsuleFlowParams params;
  params.kernel = s.kernel;
  // Repulsion strengths from the stiffest capsule (membrane/repulsion.hpp).
  double kb = 0, ks = 0;
  for (std::size_t k = 0; k < caps.size(); ++k) { kb = std::max(kb, d.kappa_b[k]); ks = std::max(ks, d.kappa_s[k]); }
  if (caps.size() > 1) {
    params.repulsion = membrane::defaultRepulsion(kb, ks);
    for (int a = 0; a < 3; ++a)
      params.repulsion.period[a] = box.periodic(a) ? double(box.nodes[a]) : 0.0;
  }
  if (s.wall_repulsion && !caps.empty()) {
    params.wall_repulsion = true;
    params.wall = membrane::defaultRepulsion(kb, ks);
  }
  CapsuleFlow flow(std::move(fluid), std::move(caps), params);

  io::CheckpointInfo restored;
  if (options.resume) {  // validated before any output is touched
    auto x = flow.positions();
    restored = io::readCheckpoint(checkpointPath(out_dir), scene_hash, flow.fluid(), x);
    flow.setPositions(x);
    // series.h5 as it was at the checkpoint: a kill inside an HDF5 write can
    // leave the file on disk unreadable (checkpoint.hpp).
    for (const auto& [name, bytes] : restored.files) {
      if (name != fs::path(name).filename().string() || name.empty() || name[0] == '.')
        throw std::runtime_error("checkpoint " + checkpointPath(out_dir) + " names an output file '" + name +
                                 "' outside the run directory");
      io::writeFileAtomically((fs::path(out_dir) / name).string(), bytes);
    }
  }
  auto file = options.resume ? io::Hdf5File::openReadWrite(h5path) : io::Hdf5File::create(h5path);
  file.setAttribute("scene", s.source);
  file.setAttribute("scene_name", s.name);
  file.setAttribute("derived", d.describe(s));
  // git_commit: this (the latest) invocation's build; git_commits: every build
  // that contributed, in order, one per line (a resume by another build appends).
  file.setAttribute("git_commit", gitCommit());
  std::string commits = options.resume && file.hasAttribute("git_commits") ? file.stringAttribute("git_commits") : "";
  if (commits.empty() && options.resume && file.hasAttribute("git_commit")) commits = file.stringAttribute("git_commit");
  const std::string last = commits.substr(commits.rfind('\n') == std::string::npos ? 0 : commits.rfind('\n') + 1);
  if (last != gitCommit()) commits += (commits.empty() ? "" : "\n") + gitCommit();
  file.setAttribute("git_commits", commits);
  file.setAttribute("build", buildDescription());
  file.setAttribute("threads", double(maxThreads()));
  file.setAttribute("a", s.a);
  file.setAttribute("time_unit_steps", d.time_unit_steps);
  file.setAttribute("time_unit", std::string(s.kind == scene::Kind::Shear ? "strain gamma_dot t" : "advection times t U_max/a"));
  // The derived values post-processing needs, as numbers (run_record.hpp).
  file.setAttribute("tau", s.fluid.tau);
  file.setAttribute("mach", d.mach);
  for (int a = 0; a < 3; ++a) file.setAttribute(std::string("nodes_") + "xyz"[a], double(d.nodes[a]));
  // The nodes simulated (half of y with numerics.symmetry), for the cost.
  for (int a = 0; a < 3; ++a) file.setAttribute(std::string("lattice_") + "xyz"[a], double(d.lattice[a]));
  // How many capsules went by halves on a symmetry plane (capsule_flow.hpp, mirror_meshes).
  double by_halves = 0;
  for (std::size_t c = 0; c < flow.capsules().size(); ++c) by_halves += flow.mirrored(c);
  file.setAttribute("capsules_by_halves", by_halves);
  // Until it ends, a run reads as interrupted: a kill -9 leaves a resumable state.
  file.setAttribute("status", std::string("interrupted"));
  // CSV copies: chosen when the run starts; a resume keeps the choice.
  const bool with_csv = options.resume && file.hasAttribute("csv") ? file.numberAttribute("csv") != 0 : options.csv;
  file.setAttribute("csv", with_csv ? 1.0 : 0.0);

  // Counting inverted elements adds two columns over each output interval:
  // the most at one step, and the fraction of its steps with any.
  auto columns = kColumns;
  if (s.count_inverted_elements) columns.insert(columns.end(), {"inverted_max", "inverted_step_fraction"});
  std::vector<io::SeriesWriter> writers;
  std::vector<std::ofstream> csv;
  std::vector<std::string> csv_paths;
  for (std::size_t k = 0; k < s.capsules.size(); ++k) {
    writers.emplace_back(file, "capsule" + std::to_string(k), columns);
    // Rows written after the checkpoint are recomputed: drop them.
    if (options.resume) writers.back().truncate(restored.series_rows.at(k));
    if (!with_csv) continue;
    csv_paths.push_back((fs::path(out_dir) / ("capsule" + std::to_string(k) + ".csv")).string());
    if (options.resume) {
      fs::resize_file(csv_paths.back(), std::uintmax_t(restored.csv_bytes.at(k)));
      csv.emplace_back(csv_paths.back(), std::ios::app);
    } else {
      csv.emplace_back(csv_paths.back());
      csv.back() << "# " << s.name << ", commit " << gitCommit() << "; positions in units of a from the box centre\n# ";
      for (std::size_t i = 0; i < columns.size(); ++i) csv.back() << (i ? "," : "") << columns[i];
      csv.back() << "\n";
    }
    csv.back().precision(17);
  }
  // Capsule surfaces at every mesh_outputs-th output (the first output
  // included); a resume keeps those up to the checkpoint's last output.
  std::vector<io::MeshSeriesWriter> meshes;
  if (d.mesh_outputs > 0)
    for (std::size_t k = 0; k < flow.capsules().size(); ++k) {
      std::vector<std::array<int, 3>> faces;
      for (const auto& f : flow.capsules()[k].restMesh().faces) faces.push_back({int(f[0]), int(f[1]), int(f[2])});
      meshes.emplace_back(file, "capsule" + std::to_string(k), faces, flow.capsules()[k].numVertices());
      if (options.resume) {
        const long rows = long(restored.series_rows.at(k));
        meshes.back().truncate(rows > 0 ? (rows - 1) / d.mesh_outputs + 1 : 0);
      }
    }
  std::unique_ptr<io::SnapshotWriter> snapshots;
  if (d.snapshot_outputs > 0) {
    std::vector<std::vector<membrane::Face>> faces;
    for (const auto& c : flow.capsules()) faces.push_back(c.restMesh().faces);
    try {
      snapshots = std::make_unique<io::SnapshotWriter>(out_dir, d.lattice, faces, options.resume);
    } catch (const std::runtime_error& e) {
      // fields.h5 is too large to copy into each checkpoint (series.h5 is):
      // a kill inside a snapshot write can leave it unreadable.
      if (!options.resume) throw;
      throw std::runtime_error((fs::path(out_dir) / "fields.h5").string() + " cannot be reopened (" + e.what() +
                               "; a kill inside a snapshot write?): move it aside and resume again; the series and "
                               "the checkpoint are intact, the snapshots from the checkpoint on are written anew");
    }
    snapshots->forgetAfter(flow.time());
  }
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  RunSummary r;
  auto snapshot = [&] {
    if (snapshots && (flow.time() % (d.snapshot_outputs * d.output_steps) == 0 || flow.time() >= d.total_steps))
      snapshots->write(flow.time(), flow.time() / d.time_unit_steps, flow.fluid(), flow.positions());
  };
  // Series rows go to the file here only; the CSV files are flushed at every
  // output (one small write each, so `tail -f` works).
  auto commitSeries = [&] {
    for (auto& w : writers) w.commit();
    for (auto& m : meshes) m.commit();
    file.flush();
  };
  // The times earlier invocations spent, to which a resume adds its own.
  // Read once, here: each checkpoint writes the running totals into the
  // series it copies, so that a resume, which restores that copy, keeps them
  // (after a kill -9 the seconds since the last checkpoint are lost).
  const auto earlier = [&](const char* total, const char* single) {
    if (!options.resume) return 0.0;
    if (file.hasAttribute(total)) return file.numberAttribute(total);
    return file.hasAttribute(single) ? file.numberAttribute(single) : 0.0;
  };
  const double wall_before = earlier("wall_seconds_total", "wall_seconds");
  const double out_before = earlier("output_seconds", "output_seconds");
  const double ckpt_before = earlier("checkpoint_seconds", "checkpoint_seconds");
  Clock::time_point t0{};  // set as the stepping starts
  auto writeTimes = [&](double wall_seconds) {
    file.setAttribute("wall_seconds_total", wall_before + wall_seconds);
    file.setAttribute("output_seconds", out_before + r.output_seconds);
    file.setAttribute("checkpoint_seconds", ckpt_before + r.checkpoint_seconds);
  };
  auto last_checkpoint = Clock::now();
  auto checkpoint = [&] {
    const auto t = Clock::now();
    writeTimes(seconds(t0, t));
    commitSeries();
    io::CheckpointInfo info;
    info.scene_hash = scene_hash;
    for (std::size_t k = 0; k < writers.size(); ++k) {
      info.series_rows.push_back(writers[k].rows());
      info.csv_bytes.push_back(with_csv ? std::int64_t(fs::file_size(csv_paths[k])) : 0);
    }
    info.files.emplace_back("series.h5", io::readFileBytes(h5path));  // flushed just above
    io::writeCheckpoint(checkpointPath(out_dir), info, flow.fluid(), flow.positions());
    last_checkpoint = Clock::now();
    r.checkpoint_seconds += seconds(t, last_checkpoint);
    ++r.checkpoints;
  };
  const membrane::Vec3 flowDir(1, 0, 0), gradDir(0, 0, 1);
  std::vector<std::array<double, 3>> last_centroids(s.capsules.size());  // x, y, z of the last output (for the stop rule)
  long interval_start = flow.time();  // the step of the last output (inverted-element tally)
  auto record = [&] {
    const auto t = Clock::now();
    for (std::size_t k = 0; k < flow.capsules().size(); ++k) {
      const auto& cap = flow.capsules()[k];
      const auto m = membrane::volumeMoments(cap.positions(), cap.restMesh().faces);
      const auto td = membrane::taylorDeformation(m, flowDir, gradDir);
      const auto tp = membrane::profileDeformation(cap.positions(), cap.restMesh().faces, m.centroid, flowDir, gradDir);
      const auto E = cap.energies();
      const double area = membrane::surfaceArea(cap.positions(), cap.restMesh().faces);
      std::vector<double> row = {double(flow.time()), flow.time() / d.time_unit_steps,
                                       (m.centroid[0] - cx) / s.a, (m.centroid[1] - cy) / s.a,
                                       (m.centroid[2] - cz) / s.a, flow.meanVelocity()[k][0],
                                       flow.meanVelocity()[k][1], flow.meanVelocity()[k][2], td.D,
                                       td.inclination * 180 / 3.141592653589793,
                                       area / cap.restArea(), m.volume / cap.restVolume(), E.elastic, E.bending, tp.D};
      if (s.count_inverted_elements) {
        const auto& inv = flow.inversions()[k];
        row.push_back(inv.most);
        row.push_back(flow.time() > interval_start ? double(inv.steps) / double(flow.time() - interval_start) : 0.0);
      }
      writers[k].append(row);
      last_centroids[k] = {row[2], row[3], row[4]};
      if (!meshes.empty() && (writers[k].rows() - 1) % d.mesh_outputs == 0) {
        std::vector<std::array<double, 3>> x;
        for (const auto& v : cap.positions()) x.push_back({v[0], v[1], v[2]});
        meshes[k].append(flow.time() / d.time_unit_steps, x);
      }
      if (!with_csv) continue;
      for (std::size_t i = 0; i < row.size(); ++i) csv[k] << (i ? "," : "") << row[i];
      csv[k] << "\n";
      csv[k].flush();
    }
    flow.resetInversions();
    interval_start = flow.time();
    snapshot();
    r.output_seconds += seconds(t, Clock::now());
  };
  // The stop rule sees every output, those before a resume included (read
  // back from the series as far as the checkpoint).
  const auto stop_rule = makeStopRule(s, d);
  t0 = Clock::now();
  const long start = flow.time();
  if (!options.resume) {
    record();
    if (stop_rule) stop_rule->afterOutput(flow.time() / d.time_unit_steps, last_centroids);
    checkpoint();  // so that a run killed at any time can be resumed
  } else if (stop_rule) {
    std::vector<std::map<std::string, std::vector<double>>> past;
    for (std::size_t k = 0; k < s.capsules.size(); ++k) past.push_back(io::readSeries(file, "capsule" + std::to_string(k)));
    const std::size_t rows = past.empty() ? 0 : past[0].at("time").size();
    for (std::size_t i = 0; i < rows; ++i) {
      std::vector<std::array<double, 3>> c;
      for (const auto& p : past) c.push_back({p.at("x")[i], p.at("y")[i], p.at("z")[i]});
      stop_rule->afterOutput(past[0].at("time")[i], c);
    }
  }
  const double fluid_nodes = d.latticeNodes();
  try {
    while (flow.time() < d.total_steps) {
      const long n = std::min(d.output_steps - flow.time() % d.output_steps, d.total_steps - flow.time());
      long done = 0;
      for (; done < n && !interrupted(); ++done) flow.step();
      // SIGINT/SIGTERM: keep what was computed, resumable. A stop that lands
      // exactly on an output step still writes that output first, or the
      // resumed run (which continues to the next output) would skip it.
      if (interrupted() && done < n) {
        r.interrupted = true;
        break;
      }
      // A blow-up shows in the mass and the fastest node (one pass, every output).
      const auto sum = flow.fluid().summary();
      if (!std::isfinite(sum.mass) || !std::isfinite(sum.max_speed) || std::fabs(sum.mass / fluid_nodes - 1) > 0.5)
        throw SimulationFailure("the fluid became unstable (mass " + std::to_string(sum.mass / fluid_nodes) +
                                " per node) at step " + std::to_string(flow.time()) +
                                ": lower the Mach number or raise tau");
      const double mach = sum.max_speed / std::sqrt(lattice::cs2);
      if (mach > kMachHardLimit)
        throw SimulationFailure("Ma reached " + std::to_string(mach) + " > " + std::to_string(kMachHardLimit) +
                                " at step " + std::to_string(flow.time()) + ": the flow has left the method's range");
      record();
      if (stop_rule) r.stop_reason = stop_rule->afterOutput(flow.time() / d.time_unit_steps, last_centroids);
      // Checkpoints only at output steps, so the series and the state agree.
      if (flow.time() >= d.total_steps || !r.stop_reason.empty() ||
          seconds(last_checkpoint, Clock::now()) >= options.checkpoint_seconds)
        checkpoint();
      if (progress)
        progress(double(flow.time()) / d.total_steps, flow.time() / d.time_unit_steps,
                 fluid_nodes * double(flow.time() - start) / seconds(t0, Clock::now()) / 1e6);
      if (!r.stop_reason.empty()) break;  // decided: the normal end, status finished
      if (interrupted()) {
        r.interrupted = true;
        break;
      }
    }
    if (r.interrupted) checkpoint();
  } catch (const SimulationFailure& e) {
    // The last good checkpoint stays; the reason and the rows up to the failure go into the output.
    r.failure = e.what();
    file.setAttribute("failure", r.failure);
    commitSeries();
  }
  r.steps = flow.time();
  r.wall_seconds = seconds(t0, Clock::now());
  r.mlups = fluid_nodes * double(r.steps - start) / r.wall_seconds / 1e6;
  file.setAttribute("wall_seconds", r.wall_seconds);
  writeTimes(r.wall_seconds);
  file.setAttribute("steps_done", double(r.steps));
  if (r.failure.empty()) file.removeAttribute("failure");  // a resume that got through clears an old failure
  if (!r.stop_reason.empty()) {
    file.setAttribute("stop_reason", r.stop_reason);
    file.setAttribute("stopped_at_time", flow.time() / d.time_unit_steps);
  }
  file.setAttribute("status", std::string(!r.failure.empty() ? "failed" : r.interrupted ? "interrupted" : "finished"));
  file.flush();
  return r;
}

}  // namespace softpair::run
