// softpair: the command-line tool. It parses arguments and calls the library;
// errors become one line on stderr and a non-zero exit.
#include <omp.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/critical_summary.hpp"
#include "analysis/duct_migration_summary.hpp"
#include "analysis/duct_pair_summary.hpp"
#include "analysis/pair_dynamics_summary.hpp"
#include "analysis/shear_pair_summary.hpp"
#include "cli/args.hpp"
#include "io/json.hpp"
#include "lattice/fluid.hpp"
#include "perf/bench.hpp"
#include "perf/capsule_bench.hpp"
#include "run/version.hpp"
#include "rung.hpp"
#include "run/run_record.hpp"
#include "run/scene_run.hpp"
#include "run/sweep.hpp"
#include "scene/duct_flow.hpp"
#include "scene/scene.hpp"

namespace {

using namespace softpair;

const char* kUsage = R"(usage: softpair COMMAND [options]

commands:
  bench      time the fused fluid step against the measured bandwidth roofline
             --nx N --ny N --nz N (or --size N)   periodic box, default 128^3
             --precision fp64|fp32  --collision bgk|trt  --threads T
             --force uniform|field  --tau T  --repetitions R  --steps S  --json
             --capsules N [--faces F --a A]: cost of N capsules in a duct
             (default the paper's pair box 560x160x80, a = 16, 5120 faces)
             in its flow at --re-c R (default 10; 0: fluid at rest);
             --half: its half y >= 0 by symmetry; --compare-half: whole and
             half alternately (--repetitions rounds), with the median ratios;
             in the half box the capsules go by halves (mirror symmetry) unless
             --whole-meshes; --compare-mirror: both, alternately
  validate   run a rung of the validation ladder: validate RUNG [--quick] [--json]
             rungs: fluid, membrane, capsule-shear, shear-pair, duct-migration
  run        run a scene: run SCENE.toml [--out DIR] [--set section.key=value ...] [--no-csv]
             or continue one: run --resume DIR (SIGINT/SIGTERM checkpoint and stop, exit 4)
             [--extend T]: first lengthen an interrupted run to T (advection times or strain)
             --checkpoint-seconds S   wall time between checkpoints (default 300; 0 = every output)
  sweep      run a figure's run table: sweep SWEEP.toml [--tier T] [--out DIR] [-j N]
             [--checkpoint-seconds S] [--list] [--no-post] [--only P,...] (reproductions/README.md):
             reuses finished runs, resumes interrupted ones, starts missing ones,
             then post-processes; exit 3 if runs failed, 4 if interrupted
             on a Slurm cluster: --submit slurm [--slurm-time T] [--slurm-partition P]
             [--threads N] [--slurm-signal S] [--slurm-max-parallel N] [--slurm-arg --opt=v ...]
             submits the runs to start or resume as one job array and exits
             (each task runs: sweep SWEEP.toml --task NAME; requeued at the time limit)
  check      print a scene's derived lattice values and warnings: check SCENE.toml [--set ...]
  duct       steady flow in a rectangular duct: profile (CSV) for a plot
             --out DIR  --nodes N (across 2h)  --re RE_C  --tau T  --precision  --collision
  analyse    post-process finished runs: analyse shear-pair|speed-accuracy|duct-migration|duct-pair|pair-dynamics|pair-outlines|critical-la --out DIR RUN_DIR...
             (pair-dynamics: --vary La|z0|dx0, the parameter the figure varies;
             --claims varied|confinement, the paper's statements it judges)
             [--reference CSV --reference-run NAME --reference-strain-max S]
             (duct-migration: --reference-run NAME adds errors against that run)
  version    print the git commit and build
)";

lattice::FluidParams fluidOptions(cli::Args& a) {
  lattice::FluidParams p;
  p.tau = a.number("tau", 1.0);
  p.precision = lattice::parsePrecision(a.text("precision", "fp64"));
  p.collision = lattice::parseCollision(a.text("collision", "bgk"));
  p.trt_magic = a.number("magic", 3.0 / 16.0);
  p.validate();
  return p;
}

int capsuleBench(cli::Args& a, long capsules) {
  perf::CapsuleBenchConfig cfg;
  cfg.capsules = int(capsules);
  cfg.box = boundary::ductBox(a.integer("nx", 560), a.integer("ny", 160), a.integer("nz", 80));
  cfg.box.validate();
  cfg.fluid = fluidOptions(a);
  cfg.radius = a.number("a", 16);
  const long faces = a.integer("faces", 5120);
  int k = 0;
  while (20L << (2 * k) < faces && k < 7) ++k;
  if (20L << (2 * k) != faces) throw std::invalid_argument("--faces must be 20*4^k (1280, 5120, 20480, ...)");
  cfg.subdivisions = k;
  cfg.threads = int(a.integer("threads", 2));
  cfg.steps = a.integer("steps", 20);
  if (cfg.threads < 1 || cfg.steps < 1) throw std::invalid_argument("--threads and --steps must be >= 1");
  const bool json = a.flag("json");
  const bool compare_half = a.flag("compare-half");
  const bool compare_mirror = a.flag("compare-mirror");
  cfg.half = a.flag("half");
  cfg.mirror = !a.flag("whole-meshes");
  cfg.re_c = a.number("re-c", 10);
  const long rounds = a.integer("repetitions", 3);
  a.finish();
  if (compare_half) {
    std::cout << perf::compareHalfBox(cfg, int(rounds)) << "\n";
    return 0;
  }
  if (compare_mirror) {
    std::cout << perf::compareMirror(cfg, int(rounds)) << "\n";
    return 0;
  }
  const auto r = perf::runCapsuleBench(cfg);
  if (json) std::cout << r.toJson(cfg) << "\n";
  else
    std::printf("%d capsules of %ld faces in %ldx%ldx%ld: fluid %.2f ms/step, membrane %.2f, spread %.2f, "
                "interpolate+advect %.2f -> capsules cost %.1f %% of the fluid step\n",
                cfg.capsules, faces, cfg.box.nodes[0], cfg.box.nodes[1], cfg.box.nodes[2], r.fluid_ms, r.membrane_ms,
                r.spread_ms, r.interpolate_ms, 100 * r.overhead_fraction);
  return 0;
}

int bench(cli::Args& a) {
  if (const long capsules = a.integer("capsules", 0); capsules > 0) return capsuleBench(a, capsules);
  perf::BenchConfig cfg;
  const long size = a.integer("size", 128);
  cfg.box = boundary::periodicBox(a.integer("nx", size), a.integer("ny", size), a.integer("nz", size));
  cfg.box.validate();
  cfg.fluid = fluidOptions(a);
  const std::string force = a.text("force", "uniform");
  if (force == "uniform") cfg.fluid.body_force = {1e-6, 0, 0};
  else if (force == "field") { cfg.fluid.body_force = {1e-6, 0, 0}; cfg.fluid.force_field = true; }
  else if (force != "none") throw std::invalid_argument("--force '" + force + "' is not one of none, uniform, field");
  cfg.threads = int(a.integer("threads", 2));
  if (cfg.threads < 1) throw std::invalid_argument("--threads must be >= 1");
  cfg.repetitions = int(a.integer("repetitions", 5));
  if (cfg.repetitions < 1) throw std::invalid_argument("--repetitions must be >= 1");
  cfg.steps = a.integer("steps", 0);
  if (cfg.steps < 0) throw std::invalid_argument("--steps must be >= 0");
  const bool json = a.flag("json");
  a.finish();
  const auto r = perf::runBench(cfg);
  if (json) std::cout << r.toJson(cfg) << "\n";
  else
    std::printf("%ldx%ldx%ld %s %s, %d threads: %.1f MLUPS (median of %zu), triad %.1f GB/s, %g B/update -> "
                "roofline %.1f MLUPS, fraction %.3f; in-place update %.1f GB/s, fraction %.3f\n",
                cfg.box.nodes[0], cfg.box.nodes[1], cfg.box.nodes[2], lattice::name(cfg.fluid.precision),
                lattice::name(cfg.fluid.collision), r.threads, r.mlups_median, r.mlups.size(), r.bandwidth_gbs,
                r.bytes_per_update, r.roofline_mlups, r.roofline_fraction, r.bandwidth_update_gbs,
                r.roofline_fraction_update);
  return 0;
}

int validate(cli::Args& a) {
  const bool quick = a.flag("quick"), json = a.flag("json");
  const auto rungs = a.positionals();
  a.finish();
  if (rungs.size() != 1) throw std::invalid_argument("validate needs exactly one rung name (e.g. 'fluid')");
  const auto rep = validation::runRung(rungs[0], quick);
  if (json) std::cout << rep.toJson() << "\n";
  std::cerr << rep.toText();
  return rep.allPass() ? 0 : 1;
}

std::vector<std::string> overrides(cli::Args& a) {
  std::vector<std::string> o;
  while (auto v = a.value("set")) o.push_back(*v);
  return o;
}

int check(cli::Args& a) {
  const auto sets = overrides(a);
  const auto files = a.positionals();
  a.finish();
  if (files.size() != 1) throw std::invalid_argument("check needs exactly one scene file");
  const auto s = scene::loadScene(files[0], sets);
  std::cout << scene::derive(s).describe(s);
  return 0;
}

// SIGINT/SIGTERM ask the run of this process to checkpoint and stop.
volatile std::sig_atomic_t g_interrupt = 0;
extern "C" void onStopSignal(int) { g_interrupt = 1; }

int runCommand(cli::Args& a) {
  run::RunOptions opt;
  opt.overrides = overrides(a);
  opt.checkpoint_seconds = a.number("checkpoint-seconds", opt.checkpoint_seconds);
  if (opt.checkpoint_seconds < 0) throw std::invalid_argument("--checkpoint-seconds must be >= 0");
  opt.csv = !a.flag("no-csv");
  opt.interrupt = &g_interrupt;
  const std::string out = a.text("out", "");
  const auto resume = a.value("resume");
  const double extend_to = a.number("extend", NAN);  // NaN: not given (a given one must be finite)
  const bool extend = !std::isnan(extend_to);
  const auto files = a.positionals();
  a.finish();
  if (extend && !resume) throw std::invalid_argument("--extend T lengthens a run being resumed: give --resume DIR");
  std::string dir;
  scene::Scene s;
  if (resume) {
    if (!files.empty() || !opt.overrides.empty() || !out.empty())
      throw std::invalid_argument("--resume DIR takes the scene and overrides stored in DIR; give nothing else");
    dir = *resume;
    opt.resume = true;
    if (extend) run::extendRun(dir, extend_to);
    opt.overrides = run::readOverrides(dir);
    s = scene::loadScene(run::sceneCopyPath(dir), opt.overrides);
  } else {
    if (files.size() != 1) throw std::invalid_argument("run needs exactly one scene file (or --resume DIR)");
    s = scene::loadScene(files[0], opt.overrides);
    dir = out.empty() ? "out/" + std::filesystem::path(files[0]).stem().string() : out;
  }
  const auto d = scene::derive(s);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  std::cerr << d.describe(s);
  const bool tty = isatty(2);
  double last = -1, f0 = -1;
  const auto start = std::chrono::steady_clock::now();
  const auto r = run::runScene(s, d, dir, opt, [&](double f, double t, double mlups) {
    if (f0 < 0) f0 = f;  // a resumed run starts part-way
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = f > f0 ? el * (1 - f) / (f - f0) : 0;
    if (tty) std::fprintf(stderr, "\r%5.1f %%  t = %.3f  %.0f MLUPS  ETA %.0f s   ", 100 * f, t, mlups, eta);
    else if (f - last >= 0.1 || f >= 1) {
      std::fprintf(stderr, "progress %5.1f %%  t = %.3f  %.0f MLUPS  ETA %.0f s\n", 100 * f, t, mlups, eta);
      last = f;
    }
  });
  if (tty) std::fprintf(stderr, "\n");
  if (!r.failure.empty()) {
    std::cerr << "softpair: run stopped: " << r.failure << " (recorded in " << dir << "/series.h5)\n";
    return 3;
  }
  if (r.already_finished) {
    std::cerr << "softpair: " << dir << " has finished (" << r.steps << " steps"
              << (r.stop_reason.empty() ? "" : "; stopped once decided: " + r.stop_reason) << "); nothing to resume\n";
    return 0;
  }
  if (!r.stop_reason.empty()) std::cerr << "softpair: stopped once decided: " << r.stop_reason << "\n";
  if (r.interrupted) {
    std::cerr << "softpair: interrupted at step " << r.steps << "; checkpoint written, continue with: softpair run --resume "
              << dir << "\n";
    return 4;
  }
  std::fprintf(stderr, "done: %ld steps in %.1f s (%.0f MLUPS), outputs %.2f s, checkpoints %.2f s (%d) -> %s/series.h5\n",
               r.steps, r.wall_seconds, r.mlups, r.output_seconds, r.checkpoint_seconds, r.checkpoints, dir.c_str());
  return 0;
}

extern "C" void onSweepStopSignal(int) { run::requestSweepStop(); }

int sweepCommand(cli::Args& a) {
  run::SweepOptions opt;
  opt.tier = a.text("tier", "");
  opt.out = a.text("out", "");
  opt.jobs = int(a.integer("j", 1));
  opt.checkpoint_seconds = a.number("checkpoint-seconds", opt.checkpoint_seconds);
  if (opt.checkpoint_seconds < 0) throw std::invalid_argument("--checkpoint-seconds must be >= 0");
  opt.list = a.flag("list");
  opt.post = !a.flag("no-post");
  if (const auto given = a.value("only")) {
    const std::string& only = *given;
    std::stringstream list(only + ",");  // the trailing comma ends the last pattern
    for (std::string p; std::getline(list, p, ',');) {
      if (p.empty()) throw std::invalid_argument("--only: an empty pattern (give NAME[,NAME...], shell patterns allowed)");
      opt.only.push_back(p);
    }
  }
  opt.task = a.text("task", "");
  opt.submit = a.text("submit", "");
  bool slurm_given = false;  // a scheduler's settings without --submit are a mistake, not ignored
  if (auto v = a.value("slurm-time")) opt.slurm.time = *v, slurm_given = true;
  if (auto v = a.value("slurm-partition")) opt.slurm.partition = *v, slurm_given = true;
  const auto integer = [&](const char* name, int& to) {
    const long unset = std::numeric_limits<long>::min(), v = a.integer(name, unset);
    if (v == unset) return;
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw std::invalid_argument(std::string("option --") + name + ": out of range");
    to = int(v), slurm_given = true;
  };
  integer("threads", opt.slurm.threads);
  integer("slurm-signal", opt.slurm.signal_seconds);
  integer("slurm-max-parallel", opt.slurm.max_parallel);
  if (auto v = a.value("slurm-arg")) {
    opt.slurm.extra.push_back(*v), slurm_given = true;
    while (auto w = a.value("slurm-arg")) opt.slurm.extra.push_back(*w);
  }
  const auto files = a.positionals();
  a.finish();
  if (opt.submit.empty() && slurm_given) throw std::invalid_argument("sweep: the --slurm-* and --threads options need --submit slurm");
  if (files.size() != 1) throw std::invalid_argument("sweep needs exactly one sweep file (e.g. reproductions/fig02/sweep.toml)");
  // Handlers first: a scheduler's warning may come while the table loads.
  std::signal(SIGINT, onSweepStopSignal);
  std::signal(SIGTERM, onSweepStopSignal);
  const auto spec = run::loadSweep(files[0]);
  return run::runSweep(spec, opt);
}

int demo(cli::Args& a) {
  scene::DuctFlowConfig cfg;
  const std::filesystem::path out = a.text("out", "out/demo");
  cfg.nodes_short = a.integer("nodes", 40);
  cfg.reynolds = a.number("re", 10.0);
  cfg.fluid = fluidOptions(a);
  a.finish();
  const auto r = scene::runDuctFlow(cfg);
  std::filesystem::create_directories(out);
  const auto tmp = out / "duct_profile.csv.tmp";
  {
    std::ofstream f(tmp);
    f << "# softpair demo: steady body-force-driven flow in a rectangular duct, w/h = " << cfg.aspect << "\n"
      << "# Re_c = U_max h/nu = " << cfg.reynolds << ", 2h = " << cfg.nodes_short << " nodes, tau = " << cfg.fluid.tau
      << ", " << lattice::name(cfg.fluid.collision) << " " << lattice::name(cfg.fluid.precision) << "\n"
      << "# steps " << r.steps << ", wall " << r.wall_seconds << " s, threads " << run::maxThreads()
      << ", commit " << run::gitCommit() << "\n"
      << "# relative L2 error vs series solution: " << r.l2_error << "\n"
      << "# axis,position_over_h,u_sim_over_umax,u_exact_over_umax\n";
    f.precision(10);
    for (std::size_t i = 0; i < r.z.size(); ++i)
      f << "z," << r.z[i] << "," << r.uz_sim[i] / r.u_max_analytic << "," << r.uz_exact[i] / r.u_max_analytic << "\n";
    for (std::size_t i = 0; i < r.y.size(); ++i)
      f << "y," << r.y[i] << "," << r.uy_sim[i] / r.u_max_analytic << "," << r.uy_exact[i] / r.u_max_analytic << "\n";
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, out / "duct_profile.csv");
  std::printf("duct flow: %ld steps, U_max %.5f (target %.5f, Ma %.3f), L2 error %.2e, %.1f s -> %s\n", r.steps,
              r.u_max, r.u_max_analytic, r.mach, r.l2_error, r.wall_seconds, (out / "duct_profile.csv").c_str());
  return 0;
}

// Post-processing of finished runs (the figures' make targets call this).
int analyse(cli::Args& a) {
  analysis::ShearPairReference ref;
  ref.csv = a.text("reference", "");
  ref.run = a.text("reference-run", "");
  ref.strain_max = a.number("reference-strain-max", ref.strain_max);
  const std::string out = a.text("out", "");
  // parsed before any run is read: a bad value is refused naming itself
  const auto vary = analysis::parsePairVary(a.text("vary", "La"));
  const auto claims = analysis::parsePairClaimSet(a.text("claims", "varied"));
  auto args = a.positionals();
  a.finish();
  if (args.empty()) throw std::invalid_argument("analyse needs a kind: shear-pair, speed-accuracy, duct-migration, duct-pair, pair-dynamics, pair-outlines or critical-la");
  const std::string kind = args.front();
  args.erase(args.begin());
  if (out.empty()) throw std::invalid_argument("analyse " + kind + " needs --out DIR");
  if (args.empty()) throw std::invalid_argument("analyse " + kind + " needs at least one run directory");
  std::vector<run::RunRecord> runs;
  for (const auto& dir : args) runs.push_back(run::loadRunRecord(dir));
  std::filesystem::create_directories(out);
  if (kind == "shear-pair") {
    const auto s = analysis::summariseShearPairs(runs, ref);
    io::writeTextAtomically(out + "/summary.json", s.json);
    std::printf("shear-pair: %zu runs, %s -> %s/summary.json\n", runs.size(),
                s.all_expected ? "every outcome as the paper reports" : "SOME OUTCOMES DIFFER FROM THE PAPER", out.c_str());
    return 0;
  }
  if (kind == "duct-migration") {
    analysis::DuctMigrationOptions opt;
    opt.reference_run = ref.run;
    const auto s = analysis::summariseDuctMigration(runs, opt);
    io::writeTextAtomically(out + "/summary.json", s.json);
    if (!opt.reference_run.empty()) io::writeTextAtomically(out + "/errors.dat", s.table);
    std::printf("duct-migration: %zu runs, %d at an equilibrium, %d of them on a symmetry line, %d failed -> %s/summary.json\n",
                runs.size(), s.reached, s.on_line, s.failed, out.c_str());
    return 0;
  }
  if (kind == "duct-pair") {
    const auto s = analysis::summariseDuctPairs(runs);
    io::writeTextAtomically(out + "/summary.json", s.json);
    io::writeTextAtomically(out + "/map.dat", s.map_table);
    int captures = 0;
    for (const auto& c : s.statements.cells) captures += c.captures;
    std::printf("duct-pair: %zu runs, %d captured, %d undecided (map at a = %g) -> %s/summary.json, map.dat\n", runs.size(),
                captures, s.statements.undecided, s.statements.map_a, out.c_str());
    return 0;
  }
  if (kind == "pair-outlines") {
    std::ostringstream times;
    for (const auto& r : runs) {
      const auto t = analysis::writePairOutlines(r, 6);
      times << "{\"name\": " << io::jsonString(r.name) << ", \"times\": [";
      for (std::size_t i = 0; i < t.size(); ++i) times << (i ? ", " : "") << io::jsonNumber(t[i]);
      times << "]}" << (&r == &runs.back() ? "" : ",\n  ");
    }
    io::writeTextAtomically(out + "/outlines.json", "{\"snapshots\": [\n  " + times.str() + "]}\n");
    std::printf("pair-outlines: %zu runs, 6 snapshots each -> <run>/outlines.dat, %s/outlines.json\n", runs.size(), out.c_str());
    return 0;
  }
  if (kind == "pair-dynamics") {
    const auto s = analysis::summarisePairDynamics(runs, vary, {}, claims);
    io::writeTextAtomically(out + "/summary.json", s.json);
    io::writeTextAtomically(out + "/dynamics.dat", s.table);
    std::printf("pair-dynamics: %d pairs (%d stable), %d single capsules, %d failed -> %s/summary.json, dynamics.dat\n",
                s.pairs, s.stable, s.singles, s.failed, out.c_str());
    return 0;
  }
  if (kind == "critical-la") {
    const auto s = analysis::summariseCriticalLa(runs);
    io::writeTextAtomically(out + "/summary.json", s.json);
    io::writeTextAtomically(out + "/rates.dat", s.table);
    auto zero = [](bool ok, const analysis::RateZero& z) {
      char b[96];
      if (!ok) return std::string("none");
      std::snprintf(b, sizeof b, "La = %.3g +- %.2g%s", z.value, z.err, z.bracketed ? "" : " (NOT BRACKETED)");
      return std::string(b);
    };
    std::printf("critical-la: %d runs fitted, %d failed; rate zero, single: %s; pairs: %s -> %s/summary.json, rates.dat\n",
                s.fitted, s.failed, zero(s.have_zero, s.zero).c_str(), zero(s.have_zero_pair, s.zero_pair).c_str(), out.c_str());
    return 0;
  }
  if (kind == "speed-accuracy") {
    if (ref.run.empty()) throw std::invalid_argument("analyse speed-accuracy needs --reference-run NAME");
    const auto s = analysis::summariseSpeedAccuracy(runs, ref.run, ref);
    io::writeTextAtomically(out + "/speed_accuracy.json", s.json);
    io::writeTextAtomically(out + "/speed_accuracy.dat", s.table);
    std::printf("speed-accuracy: %zu runs -> %s/speed_accuracy.json, speed_accuracy.dat\n", runs.size(), out.c_str());
    return 0;
  }
  throw std::invalid_argument("analyse: unknown kind '" + kind + "' (shear-pair, speed-accuracy, duct-migration, duct-pair, pair-dynamics, pair-outlines or critical-la)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = argv[1];
  try {
    cli::Args args(argc, argv, 2);
    if (cmd == "bench") return bench(args);
    if (cmd == "validate") return validate(args);
    if (cmd == "duct" || cmd == "demo") return demo(args);
    if (cmd == "run") return runCommand(args);
    if (cmd == "check") return check(args);
    if (cmd == "sweep") return sweepCommand(args);
    if (cmd == "analyse") return analyse(args);
    if (cmd == "version") {
      args.finish();
      std::cout << "softpair " << run::gitCommit() << " (" << run::buildDescription() << ")\n";
      return 0;
    }
    if (cmd == "help" || cmd == "--help" || cmd == "-h") {
      std::cout << kUsage;
      return 0;
    }
    throw std::invalid_argument("unknown command '" + cmd + "' (try softpair help)");
  } catch (const std::exception& e) {
    std::cerr << "softpair: error: " << e.what() << "\n";
    return 2;
  }
}
