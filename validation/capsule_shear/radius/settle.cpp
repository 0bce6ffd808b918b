// capsule_settle: the hydrodynamic radius of an immersed-boundary capsule from
// its settling speed (issue 15, item 2). A stiff, initially spherical capsule of
// nominal radius a in a fully periodic cube of edge L carries a force F
// (shared among its vertices by rest area, run::CapsuleFlowParams::capsule_force);
// the fluid carries -F/L^3 per node, so the total momentum stays zero. Its
// terminal speed U is then the Stokes drag of a simple cubic array,
// F = 6 pi mu R U K(phi(R)) (Hasimoto 1959; Sangani & Acrivos 1982), solved for
// R = R_eff; delta = R_eff - a. Prints one JSON object (with provenance).
//
// usage: capsule_settle [--kernel 2pt|3pt|4pt] [--a A] [--box L/a] [--faces N]
//                       [--re Re_S] [--ca Ca_S] [--precision fp64|fp32]
//                       [--mesh-radius-offset D] [--max-steps N] [--tau T]
// Re_S = U_S a / nu and Ca_S = mu U_S / kappa_s with U_S = F/(6 pi mu a), the
// unbounded Stokes speed of the nominal sphere. --mesh-radius-offset D builds
// the mesh at a - D (the scene option numerics.hydrodynamic_radius_correction).
// --tau (BGK, default 1): delta depends on tau (0.445, 0.393, 0.221 at
// tau = 0.8, 1, 1.5; README), so a scene at another tau needs its own.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/stokes_drag.hpp"
#include "membrane/mesh.hpp"
#include "membrane/volume.hpp"
#include "run/capsule_flow.hpp"
#include "run/version.hpp"

using namespace softpair;

int main(int argc, char** argv) {
  std::string kernel = "3pt", precision = "fp64";
  double a = 8, box_in_a = 8, re = 0.01, ca = 1e-3, offset = 0, tau = 1;
  long faces = 1280, max_steps = 200000;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      const std::string v = argv[++i];
      if (k == "--kernel") kernel = v;
      else if (k == "--precision") precision = v;
      else if (k == "--a") a = std::stod(v);
      else if (k == "--box") box_in_a = std::stod(v);
      else if (k == "--faces") faces = std::stol(v);
      else if (k == "--re") re = std::stod(v);
      else if (k == "--ca") ca = std::stod(v);
      else if (k == "--mesh-radius-offset") offset = std::stod(v);
      else if (k == "--max-steps") max_steps = std::stol(v);
      else if (k == "--tau") tau = std::stod(v);
      else throw std::invalid_argument("unknown option " + k);
    }
    int level = 0;
    while (20 * (1L << (2 * level)) < faces) ++level;
    if (20 * (1L << (2 * level)) != faces) throw std::invalid_argument("--faces must be 20*4^k");
    if (!(tau > 0.51 && tau < 10)) throw std::invalid_argument("--tau must lie in (0.51, 10)");
    const double pi = 3.141592653589793, nu = (tau - 0.5) / 3;
    const long n = std::lround(box_in_a * a);
    const double U_S = re * nu / a, F = 6 * pi * nu * a * U_S, kappa_s = nu * U_S / ca;
    const coupling::Vec3 force{0, 0, -F};
    const auto box = boundary::periodicBox(n, n, n);
    lattice::FluidParams fp;
    fp.tau = tau;
    fp.force_field = true;
    fp.precision = lattice::parsePrecision(precision);
    fp.body_force = run::counterForceDensity({force}, box);
    auto fluid = lattice::Fluid::create(box, fp);
    fluid->initialise([](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
    membrane::CapsuleParams cp;
    cp.law = membrane::ElasticLaw::neoHookean(kappa_s);
    const double c0 = 0.5 * (n - 1);  // the box centre (between nodes for even n)
    std::vector<membrane::Capsule> caps;
    caps.emplace_back(membrane::icosphere(level, a - offset, membrane::Vec3(c0, c0, c0)), cp);
    run::CapsuleFlowParams params;
    params.kernel = coupling::parseKernel(kernel);
    params.capsule_force = {force};
    run::CapsuleFlow flow(std::move(fluid), std::move(caps), params);
    const auto& cap = flow.capsules()[0];
    const double V0 = cap.restVolume();
    // The slowest decaying mode of the periodic box relaxes in L^2/(4 pi^2 nu)
    // steps: after 8 of those (transient below 4e-4) U is measured as the
    // vertex-mean displacement over exactly one lattice spacing of travel divided
    // by its steps. U oscillates by a few 0.1 % with the capsule's position on
    // the lattice (period 1 dx); one full period averages that out. A slow
    // decline of U afterwards (0.1 % per 3 dx travelled, a = 6) is why the
    // window is the first period, not a long average.
    const long chunk = std::max(50L, std::lround(double(n) * n / (4 * pi * pi * nu)));
    auto meanZ = [&] {
      double z = 0;
      for (const auto& x : cap.positions()) z += x.z();
      return z / double(cap.positions().size());
    };
    std::vector<double> history;  // mean U per chunk, transient included
    double U = 0, dvmax = 0, u_lo = 1e300, u_hi = 0;
    long window_steps = 0;
    bool converged = false;
    const auto t0 = std::chrono::steady_clock::now();
    auto chunkStep = [&](double& s, long& k) {
      flow.step();
      s += -flow.meanVelocity()[0][2];
      if (++k == chunk) {
        history.push_back(s / chunk);
        dvmax = std::max(dvmax, std::fabs(membrane::volumeMoments(cap.positions(), cap.restMesh().faces).volume / V0 - 1));
        s = 0;
        k = 0;
        return true;
      }
      return false;
    };
    double s = 0;
    long k = 0;
    while (history.size() < 8 && flow.time() < max_steps) chunkStep(s, k);
    const double z0 = meanZ();
    const long t_start = flow.time();
    const std::size_t h0 = history.size();
    while (flow.time() < max_steps) {
      if (chunkStep(s, k) && history.size() > h0) {
        u_lo = std::min(u_lo, history.back());
        u_hi = std::max(u_hi, history.back());
      }
      if (z0 - meanZ() >= 1.0) {
        window_steps = flow.time() - t_start;
        U = (z0 - meanZ()) / double(window_steps);
        converged = true;
        break;
      }
    }
    if (!converged) throw std::runtime_error("no lattice spacing travelled within --max-steps");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double R = analysis::hydrodynamicRadius(F, U, nu, double(n));
    const double phi = 4 * pi * R * R * R / (3.0 * n * n * n);
    const auto m = membrane::volumeMoments(cap.positions(), cap.restMesh().faces);
    const auto td = membrane::taylorDeformation(m, membrane::Vec3(1, 0, 0), membrane::Vec3(0, 0, 1));
    std::printf("{\"kernel\": \"%s\", \"a\": %g, \"mesh_radius\": %g, \"box_nodes\": %ld, \"faces\": %ld, "
                "\"precision\": \"%s\", \"tau\": %g, \"Re_S\": %g, \"Ca_S\": %g, \"force\": %.10g, "
                "\"U_stokes_nominal\": %.10g, \"U\": %.10g, \"Re\": %.4g, \"R_eff\": %.6f, \"delta\": %.6f, "
                "\"phi_eff\": %.6f, \"K_eff\": %.6f, \"K_nominal\": %.6f, \"D\": %.3e, \"max_volume_change\": %.3e, "
                "\"steps\": %ld, \"chunk_steps\": %ld, \"window_steps\": %ld, \"U_chunk_min\": %.10g, "
                "\"U_chunk_max\": %.10g, \"U_history\": [",
                kernel.c_str(), a, a - offset, n, faces, precision.c_str(), tau, re, ca, F, U_S, U, U * a / nu, R,
                R - a, phi, analysis::periodicDragFactor(phi),
                analysis::periodicDragFactor(4 * pi * a * a * a / (3.0 * n * n * n)), td.D, dvmax, flow.time(), chunk,
                window_steps, u_lo, u_hi);
    for (std::size_t k = 0; k < history.size(); ++k) std::printf("%s%.10g", k ? ", " : "", history[k]);
    std::printf("], \"wall_s\": %.1f, \"threads\": %d, \"git_commit\": \"%s\", \"build\": \"%s\"}\n", wall,
                run::maxThreads(), run::gitCommit().c_str(), run::buildDescription().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capsule_settle: %s\n", e.what());
    return 2;
  }
}
