// The coupled time step (lib/run/capsule_flow.hpp) on the simplest flows.
#include "run/capsule_flow.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>

#include "membrane/mesh.hpp"

using namespace softpair;

namespace {

std::unique_ptr<lattice::Fluid> periodicFluid(long n, const lattice::Vec3& u0) {
  lattice::FluidParams fp;
  fp.force_field = true;
  auto f = lattice::Fluid::create(boundary::periodicBox(n, n, n), fp);
  f->initialise([&](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = u0; });
  return f;
}

membrane::Capsule sphere(double a, const membrane::Vec3& c, double kappa_s) {
  membrane::CapsuleParams p;
  p.law = membrane::ElasticLaw::neoHookean(kappa_s);
  p.kappa_b = 0.00287 * kappa_s * a * a;
  return membrane::Capsule(membrane::icosphere(3, a, c), p);
}

TEST(CapsuleFlow, CapsuleAtRestInQuiescentFluidStaysPut) {
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(5, {12.3, 11.7, 12.1}, 1e-3));
  run::CapsuleFlow flow(periodicFluid(24, {0, 0, 0}), std::move(caps), {});
  const auto before = flow.capsules()[0].positions();
  flow.run(200);
  double moved = 0;
  for (std::size_t v = 0; v < before.size(); ++v)
    moved = std::max(moved, (flow.capsules()[0].positions()[v] - before[v]).norm());
  EXPECT_LT(moved, 1e-12);  // the rest shape carries no force: nothing may move
  EXPECT_LT(std::fabs(flow.energies()[0].total()), 1e-14 * 1e-3 * 25);  // round-off of kappa_s a^2
}

TEST(CapsuleFlow, CapsuleInUniformFlowTranslatesWithoutDeforming) {
  const lattice::Vec3 u0{0.01, -0.004, 0.002};
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(5, {12.0, 12.0, 12.0}, 1e-3));
  run::CapsuleFlow flow(periodicFluid(24, u0), std::move(caps), {});
  const auto before = flow.capsules()[0].positions();
  const long steps = 300;
  flow.run(steps);
  double err = 0;
  for (std::size_t v = 0; v < before.size(); ++v) {
    const membrane::Vec3 expected = before[v] + steps * membrane::Vec3(u0[0], u0[1], u0[2]);
    err = std::max(err, (flow.capsules()[0].positions()[v] - expected).norm());
  }
  // Galilean invariance of the LB equilibrium holds to O(u^3): the capsule
  // moves with the fluid to round-off over 3 lattice spacings of travel.
  EXPECT_LT(err, 1e-9);
  EXPECT_LT(flow.energies()[0].total(), 1e-20);
}

TEST(CapsuleFlow, SameBitsForOneAndTwoThreads) {
  // Two capsules close enough to repel, in a shear-like wall-bounded box.
  std::vector<double> out[2];
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    boundary::Box box = boundary::periodicBox(30, 20, 20);
    box.setWalls(2, {-0.01, 0, 0}, {0.01, 0, 0});
    lattice::FluidParams fp;
    fp.force_field = true;
    auto fluid = lattice::Fluid::create(box, fp);
    fluid->initialise([](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
    std::vector<membrane::Capsule> caps;
    caps.push_back(sphere(4, {10.0, 10.0, 8.0}, 2e-3));
    caps.push_back(sphere(4, {19.2, 10.0, 11.0}, 2e-3));
    run::CapsuleFlowParams p;
    p.repulsion = membrane::defaultRepulsion(1e-3, 2e-3);
    run::CapsuleFlow flow(std::move(fluid), std::move(caps), p);
    flow.run(60);
    for (const auto& c : flow.capsules())
      for (const auto& x : c.positions()) out[t - 1].insert(out[t - 1].end(), {x[0], x[1], x[2]});
    const auto u = flow.fluid().velocity(15, 10, 10);
    out[t - 1].insert(out[t - 1].end(), u.begin(), u.end());
  }
  omp_set_num_threads(2);
  ASSERT_EQ(out[0].size(), out[1].size());
  EXPECT_EQ(0, std::memcmp(out[0].data(), out[1].data(), out[0].size() * sizeof(double)));
}

// In a half box, a capsule pair centred on the symmetry plane goes by halves
// (mirror_meshes): the same trajectory as with whole meshes to FP64 round-off
// after 200 steps of a pressure-driven duct flow, with exactly symmetric
// positions, and the same bits on 1 and 2 threads; a capsule off the plane
// stays whole.
TEST(CapsuleFlow, MeshesByHalvesFollowTheWholeMeshes) {
  std::vector<membrane::Vec3> x[3];
  for (int run = 0; run <= 2; ++run) {
    const int mirror = run > 0;
    omp_set_num_threads(run == 2 ? 1 : 2);
    boundary::Box box = boundary::ductBox(40, 10, 20);
    box.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
    lattice::FluidParams fp;
    fp.force_field = true;
    fp.body_force = {2e-6, 0, 0};
    auto fluid = lattice::Fluid::create(box, fp);
    fluid->initialise([](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
    std::vector<membrane::Capsule> caps;
    caps.push_back(sphere(3.5, {10.0, -0.5, 8.0}, 2e-3));
    caps.push_back(sphere(3.5, {19.5, -0.5, 11.0}, 2e-3));
    caps.push_back(sphere(2.0, {31.0, 4.0, 9.5}, 2e-3));  // off the plane: whole
    run::CapsuleFlowParams p;
    p.repulsion = membrane::defaultRepulsion(1e-3, 2e-3);
    p.mirror_meshes = mirror;
    run::CapsuleFlow flow(std::move(fluid), std::move(caps), p);
    EXPECT_EQ(flow.mirrored(0), bool(mirror));
    EXPECT_EQ(flow.mirrored(1), bool(mirror));
    EXPECT_FALSE(flow.mirrored(2));
    flow.run(200);
    for (const auto& c : flow.capsules()) x[run].insert(x[run].end(), c.positions().begin(), c.positions().end());
    if (mirror) {
      const auto* m = flow.capsules()[0].mirror();
      const auto& y = flow.capsules()[0].positions();
      for (int v = 0; v < flow.capsules()[0].numVertices(); ++v) {
        if (!m->kept[v]) {
          EXPECT_EQ(y[v], m->reflect(y[m->vertexTwin[v]]));
        } else if (m->vertexTwin[v] == v) {
          EXPECT_EQ(y[v][1], -0.5);
        }
      }
    }
  }
  omp_set_num_threads(2);
  ASSERT_EQ(x[0].size(), x[1].size());
  ASSERT_EQ(x[1].size(), x[2].size());
  EXPECT_EQ(0, std::memcmp(x[1].data(), x[2].data(), x[1].size() * sizeof(membrane::Vec3)));
  double err = 0, mean_x = 0;
  for (std::size_t i = 0; i < x[0].size(); ++i) err = std::max(err, (x[1][i] - x[0][i]).cwiseAbs().maxCoeff());
  for (int v = 0; v < 642; ++v) mean_x += x[0][v][0] / 642;
  EXPECT_GT(mean_x - 10.0, 1e-3);  // the flow carried the capsule along
  EXPECT_LE(err, 1e-11);  // lattice units: round-off of positions ~10-40
}

TEST(CapsuleFlow, RefusesAFluidWithoutForceField) {
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(3, {6, 6, 6}, 1e-3));
  EXPECT_THROW(run::CapsuleFlow(lattice::Fluid::create(boundary::periodicBox(12, 12, 12), lattice::FluidParams{}),
                                std::move(caps), {}),
               std::invalid_argument);
}

TEST(CapsuleFlow, StopsWhenAVertexMovesTooFar) {
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(4, {10, 10, 10}, 1e-3));
  run::CapsuleFlowParams p;
  p.max_vertex_step = 0.005;  // the flow moves 0.01 per step
  run::CapsuleFlow flow(periodicFluid(20, {0.01, 0, 0}), std::move(caps), p);
  try {
    flow.step();
    FAIL() << "expected a SimulationFailure";
  } catch (const run::SimulationFailure& e) {
    EXPECT_NE(std::string(e.what()).find("capsule 0: vertex"), std::string::npos) << e.what();
  }
}

// An element flipped at the start (a vertex moved across the opposite edge):
// by default the step fails naming it; a capsule that counts inversions
// (CapsuleParams::Inversion::Count) steps on and the flow tallies the steps
// with one, until resetInversions().
TEST(CapsuleFlow, InvertedElementFailsOrIsTallied) {
  for (const bool count : {false, true}) {
    auto cap = sphere(4, {10, 10, 10}, 1e-3);
    membrane::CapsuleParams p = cap.params();
    if (count) p.inversion = membrane::CapsuleParams::Inversion::Count;
    membrane::Capsule c(cap.restMesh(), p);
    auto& x = c.positions();
    const auto& f = c.restMesh().faces[100];
    const membrane::Vec3 mid = 0.5 * (x[f[1]] + x[f[2]]);
    x[f[0]] = mid + 0.15 * (mid - x[f[0]]);
    std::vector<membrane::Capsule> caps;
    caps.push_back(std::move(c));
    run::CapsuleFlow flow(periodicFluid(20, {0, 0, 0}), std::move(caps), {});
    if (!count) {
      try {
        flow.step();
        FAIL() << "expected a SimulationFailure";
      } catch (const run::SimulationFailure& e) {
        EXPECT_NE(std::string(e.what()).find("capsule 0: element 100 is inverted"), std::string::npos) << e.what();
      }
      continue;
    }
    EXPECT_EQ(flow.inversions()[0].steps, 0);
    flow.run(3);
    EXPECT_EQ(flow.inversions()[0].most, 1);
    EXPECT_EQ(flow.inversions()[0].steps, 3);  // the flip is far too large to heal in 3 steps
    flow.resetInversions();
    EXPECT_EQ(flow.inversions()[0].steps, 0);
    EXPECT_EQ(flow.inversions()[0].most, 0);
  }
}

// Optional wall repulsion: a resting sphere whose lowest vertex is 0.3 above the
// low z wall (at z = -1/2) carries no elastic force, so without wall repulsion
// it stays put; with it the wall pushes it up. A vertex behind the wall stops
// the run naming the capsule and the vertex.
std::unique_ptr<lattice::Fluid> walledFluid(long n) {
  lattice::FluidParams fp;
  fp.force_field = true;
  boundary::Box box = boundary::periodicBox(n, n, n);
  box.setWalls(2);
  auto f = lattice::Fluid::create(box, fp);
  f->initialise([&](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
  return f;
}

double centroidZ(const run::CapsuleFlow& flow) {
  double z = 0;
  for (const auto& x : flow.capsules()[0].positions()) z += x.z();
  return z / double(flow.capsules()[0].positions().size());
}

TEST(CapsuleFlow, WallRepulsionPushesACapsuleOffTheWall) {
  const double a = 4;
  for (bool on : {false, true}) {
    std::vector<membrane::Capsule> caps;
    caps.push_back(sphere(a, {10, 10, a - 0.2}, 1e-3));
    run::CapsuleFlowParams p;
    p.wall_repulsion = on;
    p.wall = membrane::defaultRepulsion(0.0, 1e-3);
    run::CapsuleFlow flow(walledFluid(20), std::move(caps), p);
    const double z0 = centroidZ(flow);
    flow.run(50);
    if (on) EXPECT_GT(centroidZ(flow) - z0, 1e-6);
    else EXPECT_LT(std::fabs(centroidZ(flow) - z0), 1e-12);
  }
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(a, {10, 10, a - 0.7}, 1e-3));  // lowest vertex at z = -0.7, behind the wall
  run::CapsuleFlowParams p;
  p.wall_repulsion = true;
  p.wall = membrane::defaultRepulsion(0.0, 1e-3);
  run::CapsuleFlow flow(walledFluid(20), std::move(caps), p);
  try {
    flow.step();
    FAIL() << "expected a SimulationFailure";
  } catch (const run::SimulationFailure& e) {
    EXPECT_NE(std::string(e.what()).find("capsule 0: vertex"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("behind the wall"), std::string::npos) << e.what();
  }
}

}  // namespace

// An external force on a capsule (CapsuleFlowParams::capsule_force) with its
// counter-force on the fluid: the total momentum stays zero, and the capsule
// settles at a speed the periodic-array Stokes drag explains with a radius
// between the nominal a and a + 1 dx (the IB kernel's half-width bounds the
// widening; without the counter-force or with a wrong share of the force the
// speed misses the bracket). Refused without the counter-force.
TEST(CapsuleFlow, ForcedCapsuleSettlesWithZeroTotalMomentum) {
  const long n = 24;
  const double a = 4, nu = 1.0 / 6, pi = 3.141592653589793;
  const coupling::Vec3 F{0, 0, -2e-3};
  {
    std::vector<membrane::Capsule> caps;
    caps.push_back(sphere(a, {11.5, 11.5, 11.5}, 1e-2));
    run::CapsuleFlowParams p;
    p.capsule_force = {F};
    EXPECT_THROW(run::CapsuleFlow(periodicFluid(n, {0, 0, 0}), std::move(caps), p), std::invalid_argument);
  }
  lattice::FluidParams fp;
  fp.force_field = true;
  const auto box = boundary::periodicBox(n, n, n);
  fp.body_force = run::counterForceDensity({F}, box);
  auto fluid = lattice::Fluid::create(box, fp);
  fluid->initialise([&](long, long, long, double& rho, lattice::Vec3& u) { rho = 1; u = {0, 0, 0}; });
  std::vector<membrane::Capsule> caps;
  caps.push_back(sphere(a, {11.5, 11.5, 11.5}, 1e-2));
  run::CapsuleFlowParams p;
  p.capsule_force = {F};
  run::CapsuleFlow flow(std::move(fluid), std::move(caps), p);
  flow.run(1000);  // about 11 viscous times of the box, L^2/(4 pi^2 nu)
  double pz = 0;
  for (long z = 0; z < n; ++z)
    for (long y = 0; y < n; ++y)
      for (long x = 0; x < n; ++x) pz += flow.fluid().density(x, y, z) * flow.fluid().velocity(x, y, z)[2];
  const double U = -flow.meanVelocity()[0][2];
  EXPECT_LT(std::fabs(pz), 1e-9 * U * double(n * n * n));
  EXPECT_LT(std::fabs(flow.meanVelocity()[0][0]), 1e-6 * U);
  auto drag = [&](double R) {  // 6 pi mu R U K(phi(R))
    const double phi = 4 * pi * R * R * R / (3.0 * n * n * n);
    const double c = std::cbrt(phi);
    return 6 * pi * nu * R * U / (1 - 1.7601 * c + phi - 1.5593 * phi * phi);  // Hasimoto, 3 terms
  };
  EXPECT_GT(-F[2], drag(a));
  EXPECT_LT(-F[2], drag(a + 1));
}
