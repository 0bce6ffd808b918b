// Scene files (lib/scene/scene.hpp): every key is checked and every refusal
// names the key.
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace softpair::scene;

namespace {

const std::string kShear = R"(
[scene]
kind = "shear"
[flow]
Re_p = 0.1
[box]
size = [10.0, 10.0, 10.0]
[numerics]
a = 6
[[capsule]]
law = "neo-hookean"
Ca = 0.05
position = [0.0, 0.0, 0.0]
[[capsule]]
law = "skalak"
Ca = 0.05
kappa_alpha = 2.0
kappa_b = 0.00287
faces = 5120
position = [3.0, 0.0, 1.0]
[run]
strain = 2.0
)";

const std::string kDuct = R"(
[scene]
kind = "duct"
[flow]
Re_c = 10
reference_length = "h"
[box]
size = [35.0, 10.0, 5.0]
[numerics]
a = 4
[[capsule]]
La = 10
position = [0.0, 0.0, 1.0]
[run]
advection_times = 5
)";

// Two capsules in the rectangular duct of the pair figures.
const std::string kPair = R"(
[scene]
kind = "duct"
[flow]
Re_c = 10
[box]
size = [35.0, 10.0, 5.0]
[numerics]
a = 4
[[capsule]]
La = 10
position = [1.5, 0.0, 0.5]
[[capsule]]
La = 10
position = [-1.5, 0.0, -0.5]
[run]
advection_times = 50
)";

// Parsing (with overrides) and deriving must fail with a message containing `key`.
void expectRefusal(const std::string& text, const std::vector<std::string>& sets, const std::string& key) {
  try {
    derive(parseScene(text, "test.toml", sets));
    FAIL() << "accepted, expected an error naming " << key;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << "message: " << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line: " << e.what();
  }
}

TEST(Scene, ParsesTheShearExample) {
  const Scene s = parseScene(kShear, "shear.toml");
  EXPECT_EQ(s.kind, Kind::Shear);
  ASSERT_EQ(s.capsules.size(), 2u);
  EXPECT_EQ(s.capsules[1].faces, 5120);
  const Derived d = derive(s);
  EXPECT_EQ(d.nodes[0], 60);
  EXPECT_NEAR(d.gamma_dot, 0.1 * (1.0 / 6) / 36, 1e-15);        // eq. (4)
  EXPECT_NEAR(d.kappa_s[0], (1.0 / 6) * d.gamma_dot * 6 / 0.05, 1e-15);  // eq. (6)
  EXPECT_NEAR(d.kappa_b[1], 0.00287 * d.kappa_s[1] * 36, 1e-15);
  EXPECT_EQ(d.kappa_v[1], 0.0);  // no volume penalty unless asked for
  EXPECT_NEAR(derive(parseScene(kShear, "shear.toml", {"capsule.1.kappa_v=2"})).kappa_v[1], 2 * d.kappa_s[1] / 6, 1e-15);
  EXPECT_EQ(d.total_steps, std::lround(2.0 / d.gamma_dot));
}

TEST(Scene, ParsesTheDuctExample) {
  const Derived d = derive(parseScene(kDuct, "duct.toml"));
  EXPECT_EQ(d.nodes[2], 20);
  EXPECT_NEAR(d.u_max, 10 * (1.0 / 6) / 10, 1e-15);  // Re_c U_max h / nu with h = 10 nodes
  EXPECT_NEAR(d.kappa_s[0], 10 * (1.0 / 36) / 4, 1e-15);  // eq. (7)
  EXPECT_GT(d.body_force, 0);
}

TEST(Scene, OverridesApplyBeforeChecks) {
  const Scene s = parseScene(kShear, "shear.toml", {"flow.Re_p=0.3", "capsule.1.Ca=0.1", "run.strain=5"});
  EXPECT_EQ(s.reynolds, 0.3);
  EXPECT_EQ(s.capsules[1].softness, 0.1);
  EXPECT_EQ(s.run_length, 5);
}

TEST(Scene, RefusesUnknownKeys) {
  expectRefusal(kShear, {"flow.Re_c=10"}, "flow.Re_c");
  expectRefusal(kShear, {"numerics.omega=1.0"}, "numerics.omega");
  expectRefusal(kShear, {"capsule.0.La=10"}, "capsule.0.La");
  expectRefusal(kShear + "\n[extra]\nx = 1\n", {}, "extra");
}

TEST(Scene, RefusesWrongTypes) {
  expectRefusal(kShear, {"flow.Re_p=\"fast\""}, "flow.Re_p");
  expectRefusal(kShear, {"box.size=[1.0, 2.0]"}, "box.size");
  expectRefusal(kShear, {"numerics.precision=64"}, "numerics.precision");
  expectRefusal(kShear, {"capsule.0.position=3"}, "capsule.0.position");
}

TEST(Scene, RefusesOutOfRangeValues) {
  expectRefusal(kShear, {"flow.Re_p=-1"}, "flow.Re_p");
  expectRefusal(kShear, {"numerics.tau=0.5"}, "numerics.tau");
  expectRefusal(kShear, {"numerics.tau=0.505"}, "numerics.tau");  // unstable: tau - 1/2 < 0.01
  expectRefusal(kShear, {"capsule.0.Ca=0"}, "capsule.0.Ca");
  expectRefusal(kShear, {"capsule.1.faces=1000"}, "capsule.1.faces");
  expectRefusal(kShear, {"numerics.kernel=\"5pt\""}, "numerics.kernel");
  expectRefusal(kShear, {"run.strain=0"}, "run.strain");
  expectRefusal(kShear, {"capsule.0.kappa_alpha=2.0"}, "capsule.0.kappa_alpha");  // not for neo-Hookean
}

TEST(Scene, RefusesMissingKeys) {
  std::string t = kShear;
  t.replace(t.find("Re_p = 0.1"), 10, "");
  expectRefusal(t, {}, "flow.Re_p");
}

TEST(Scene, RefusesWhatTheMethodCannotDo) {
  expectRefusal(kShear, {"flow.Re_p=60"}, "flow.Re_p");                 // Ma > 0.3
  expectRefusal(kShear, {"capsule.1.position=[1.0, 0.0, 0.5]"}, "capsule.1.position");  // overlaps capsule 0
  expectRefusal(kShear, {"capsule.0.position=[0.0, 0.0, 3.9]"}, "capsule.0.position");  // into the wall
  expectRefusal(kShear, {"capsule.1.faces=80"}, "capsule.1.faces");     // mesh far coarser than the lattice
  expectRefusal(kDuct, {"capsule.0.position=[0.0, 0.0, 1.7]"}, "capsule.0.position");
  expectRefusal(kShear, {"box.size=[2.5, 10.0, 10.0]"}, "box.size");   // capsule meets its periodic image
}

// Every key of both scene kinds, with a wrong type and an out-of-range (or
// unknown) value: each error names the key.
TEST(Scene, EveryKeyIsChecked) {
  struct Bad {
    const std::string* scene;
    std::string set, key;
  };
  const std::vector<Bad> cases = {
      {&kShear, "scene.kind=3", "scene.kind"},
      {&kShear, "scene.kind=\"pipe\"", "scene.kind"},
      {&kShear, "scene.title=1", "scene.title"},
      {&kDuct, "flow.Re_c=\"ten\"", "flow.Re_c"},
      {&kDuct, "flow.Re_c=0", "flow.Re_c"},
      {&kDuct, "flow.reference_length=\"a\"", "flow.reference_length"},
      {&kDuct, "flow.reference_length=2", "flow.reference_length"},
      {&kShear, "box.size=[10.0, 10.0, -1.0]", "box.size"},
      {&kShear, "numerics.a=\"big\"", "numerics.a"},
      {&kShear, "numerics.a=1", "numerics.a"},
      {&kShear, "numerics.tau=true", "numerics.tau"},
      {&kShear, "numerics.collision=\"mrt\"", "numerics.collision"},
      {&kShear, "numerics.precision=\"fp16\"", "numerics.precision"},
      {&kShear, "numerics.kernel=3", "numerics.kernel"},
      {&kShear, "numerics.trt_magic=0", "numerics.trt_magic"},
      {&kShear, "numerics.wall_repulsion=1", "numerics.wall_repulsion"},
      {&kShear, "numerics.wall_repulsion=\"yes\"", "numerics.wall_repulsion"},
      {&kShear, "numerics.hydrodynamic_radius_correction=-0.4", "numerics.hydrodynamic_radius_correction"},
      {&kShear, "numerics.hydrodynamic_radius_correction=true", "numerics.hydrodynamic_radius_correction"},
      {&kShear, "numerics.hydrodynamic_radius_correction=1.5", "numerics.hydrodynamic_radius_correction"},  // > a/5 at a = 6
      {&kShear, "capsule.0.law=\"hooke\"", "capsule.0.law"},
      {&kShear, "capsule.0.Ca=\"soft\"", "capsule.0.Ca"},
      {&kDuct, "capsule.0.La=-1", "capsule.0.La"},
      {&kShear, "capsule.1.kappa_alpha=-2", "capsule.1.kappa_alpha"},
      {&kShear, "capsule.1.kappa_b=-0.1", "capsule.1.kappa_b"},
      {&kDuct, "capsule.0.kappa_v=-1", "capsule.0.kappa_v"},
      {&kDuct, "capsule.0.kappa_v=\"stiff\"", "capsule.0.kappa_v"},
      {&kShear, "capsule.1.faces=\"many\"", "capsule.1.faces"},
      {&kShear, "capsule.1.position=[0.0, 0.0]", "capsule.1.position"},
      {&kShear, "run.strain=\"long\"", "run.strain"},
      {&kDuct, "run.advection_times=-5", "run.advection_times"},
      {&kDuct, "run.strain=5", "run.strain"},  // the shear unit in a duct scene
      {&kShear, "run.output_every=0", "run.output_every"},
      {&kShear, "run.snapshot_every=-1", "run.snapshot_every"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    expectRefusal(*c.scene, {c.set}, c.key);
  }
}

TEST(Scene, WallRepulsionIsOffUnlessAsked) {
  EXPECT_FALSE(parseScene(kShear, "shear.toml").wall_repulsion);
  const Scene s = parseScene(kShear, "shear.toml", {"numerics.wall_repulsion=true"});
  EXPECT_TRUE(s.wall_repulsion);
  EXPECT_NE(derive(s).describe(s).find("wall repulsion"), std::string::npos);
}

// The radius correction shrinks only the meshes: kappa_s (from Ca on the
// nominal a) and the lattice stay as they were.
TEST(Scene, RadiusCorrectionShrinksOnlyTheMesh) {
  const Scene plain = parseScene(kShear, "shear.toml");
  EXPECT_EQ(plain.radius_correction, 0.0);
  EXPECT_EQ(plain.meshRadius(), plain.a);
  const Scene s = parseScene(kShear, "shear.toml", {"numerics.hydrodynamic_radius_correction=0.45"});
  EXPECT_DOUBLE_EQ(s.meshRadius(), 6 - 0.45);
  const Derived d0 = derive(plain), d = derive(s);
  EXPECT_EQ(d.kappa_s, d0.kappa_s);
  EXPECT_EQ(d.kappa_b, d0.kappa_b);
  EXPECT_EQ(d.lattice, d0.lattice);
  EXPECT_NEAR(d.mesh_edge[0] / d0.mesh_edge[0], (6 - 0.45) / 6, 1e-12);
  EXPECT_NE(d.describe(s).find("meshes at a - 0.45"), std::string::npos);
}

TEST(Scene, RunLengthInSteps) {
  std::string t = kShear;
  t.replace(t.find("strain = 2.0"), 12, "steps = 1234");
  EXPECT_EQ(derive(parseScene(t, "s.toml")).total_steps, 1234);
  expectRefusal(kShear, {"run.steps=100"}, "run.steps");   // both a strain and steps
  expectRefusal(t, {"run.steps=2.5"}, "run.steps");
}

TEST(Scene, OverrideSyntaxErrors) {
  expectRefusal(kShear, {"flow.Re_p"}, "--set 'flow.Re_p'");
  expectRefusal(kShear, {"capsule.7.Ca=0.1"}, "no capsule 7");
  expectRefusal(kShear, {"flow.Re_p=fast"}, "not valid TOML");
}

TEST(Scene, SyntaxErrorIsOneLine) {
  expectRefusal("[scene\nkind = 1", {}, "syntax");
}

}  // namespace

// max_mach lowers tau so that the wall speed sits at the requested Mach number
// (and leaves tau alone when the flow is already slower).
TEST(Scene, MaxMachLowersTauToHoldTheMachNumber) {
  const Scene fast = parseScene(kShear, "shear.toml", {"flow.Re_p=1.0", "numerics.max_mach=0.05"});
  const Derived d = derive(fast);
  EXPECT_LT(fast.fluid.tau, 1.0);
  EXPECT_NEAR(d.mach, 0.05, 1e-12);
  const Scene slow = parseScene(kShear, "shear.toml", {"flow.Re_p=0.01", "numerics.max_mach=0.05"});
  EXPECT_EQ(slow.fluid.tau, 1.0);
  EXPECT_LT(derive(slow).mach, 0.05);
  const Scene duct = parseScene(kDuct, "duct.toml", {"numerics.max_mach=0.02"});
  EXPECT_NEAR(derive(duct).mach, 0.02, 1e-12);
  expectRefusal(kShear, {"numerics.max_mach=0.5"}, "numerics.max_mach");
  expectRefusal(kShear, {"flow.Re_p=5.0", "numerics.max_mach=0.001"}, "numerics.max_mach");  // tau -> 1/2
}

namespace {
// The half box (issue 14): numerics.symmetry = "y" halves y and puts the
// origin on the mirror plane; it is refused for a capsule off the plane or a
// box with an odd node count across y, each error naming the key.
TEST(Scene, SymmetryHalvesYAndIsRefusedWhereTheSceneIsNotSymmetric) {
  const Scene s = parseScene(kDuct, "duct.toml", {"numerics.symmetry=\"y\""});
  const Derived d = derive(s);
  EXPECT_EQ(d.nodes[1], 40);
  EXPECT_EQ(d.lattice[1], 20);
  EXPECT_EQ(d.lattice[0], d.nodes[0]);
  EXPECT_EQ(d.centre[1], -0.5);
  const Derived whole = derive(parseScene(kDuct, "duct.toml"));
  EXPECT_EQ(d.u_max, whole.u_max);  // Re_c refers to the whole duct
  EXPECT_EQ(d.body_force, whole.body_force);
  const auto box = latticeBox(s, d);
  EXPECT_EQ(box.kind(1, softpair::boundary::Low), softpair::boundary::FaceKind::Symmetry);
  EXPECT_EQ(box.kind(1, softpair::boundary::High), softpair::boundary::FaceKind::BounceBack);
  EXPECT_EQ(box.nodes[1], 20);
  // Shear: y is periodic, so the half has mirror planes at both faces.
  const Scene sh = parseScene(kShear, "shear.toml", {"numerics.symmetry=\"y\""});
  const auto sbox = latticeBox(sh, derive(sh));
  EXPECT_EQ(sbox.kind(1, softpair::boundary::High), softpair::boundary::FaceKind::Symmetry);
  EXPECT_EQ(sbox.kind(2, softpair::boundary::Low), softpair::boundary::FaceKind::BounceBack);
  expectRefusal(kDuct, {"numerics.symmetry=\"y\"", "capsule.0.position=[0.0, 0.1, 1.0]"}, "capsule.0.position");
  expectRefusal(kDuct, {"numerics.symmetry=\"y\"", "box.size=[35.0, 10.25, 5.0]"}, "numerics.symmetry");  // 41 nodes
  expectRefusal(kDuct, {"numerics.symmetry=\"z\""}, "numerics.symmetry");
}
}  // namespace

namespace {
// numerics.inverted_elements: "fail" unless asked to count.
TEST(Scene, InvertedElementsKey) {
  EXPECT_FALSE(parseScene(kDuct, "duct.toml").count_inverted_elements);
  EXPECT_TRUE(parseScene(kDuct, "duct.toml", {"numerics.inverted_elements=\"count\""}).count_inverted_elements);
  EXPECT_FALSE(parseScene(kDuct, "duct.toml", {"numerics.inverted_elements=\"fail\""}).count_inverted_elements);
  expectRefusal(kDuct, {"numerics.inverted_elements=\"ignore\""}, "numerics.inverted_elements");
}
}  // namespace

namespace {
// Stop when decided (issue 13): the keys are checked like every other.
TEST(Scene, StopWhenKeys) {
  const Scene s = parseScene(kDuct, "duct.toml", {"run.stop_when=\"lateral_equilibrium\"", "run.stop_window=20.0"});
  EXPECT_EQ(s.stop_when, StopWhen::LateralEquilibrium);
  EXPECT_EQ(s.stop_window, 20.0);
  EXPECT_EQ(parseScene(kDuct, "duct.toml").stop_when, StopWhen::Never);
  expectRefusal(kShear, {"run.stop_when=\"lateral_equilibrium\""}, "run.stop_when");  // no duct
  expectRefusal(kDuct, {"run.stop_when=\"soon\""}, "run.stop_when");
  expectRefusal(kDuct, {"run.stop_when=\"lateral_equilibrium\"", "run.stop_window=0.01"}, "run.stop_window");
  expectRefusal(kDuct, {"run.stop_speed=-1"}, "run.stop_speed");
}

// capsule.*.key sets a key of every capsule (a tier shared by scenes with
// one and with two capsules).
TEST(Scene, OverrideOfEveryCapsule) {
  const std::string& two = kPair;
  const Scene s = parseScene(two, "pair.toml", {"capsule.*.faces=320", "capsule.1.faces=5120"});
  EXPECT_EQ(s.capsules[0].faces, 320);
  EXPECT_EQ(s.capsules[1].faces, 5120);  // later overrides win
  EXPECT_EQ(parseScene(kDuct, "duct.toml", {"capsule.*.La=7"}).capsules[0].softness, 7);
  expectRefusal(two, {"capsule.*.bogus=1"}, "capsule.0");
  expectRefusal(two, {"capsule.x.La=1"}, "capsule index");
}

// A pair's type decided (issue 16): two capsules in a duct, a scatter
// distance below L/2, and the key only with that rule.
TEST(Scene, PairDecidedKeys) {
  const std::vector<std::string> pair = {"run.stop_when=\"pair_decided\""};
  const std::string& two = kPair;
  const Scene s = parseScene(two, "pair.toml", {"run.stop_when=\"pair_decided\"", "run.stop_scatter_distance=8.0"});
  EXPECT_EQ(s.stop_when, StopWhen::PairDecided);
  EXPECT_EQ(s.stop_scatter_distance, 8.0);
  EXPECT_EQ(parseScene(two, "pair.toml", {"run.stop_when=\"pair_decided\""}).stop_scatter_distance, 10.0);
  expectRefusal(kDuct, {pair[0]}, "run.stop_when");                                        // one capsule
  expectRefusal(two, {pair[0], "run.stop_scatter_distance=18.0"}, "run.stop_scatter_distance");  // beyond L/2 = 17.5a
  // harmless without the rule (a pair scene run with stop_when = "never")
  EXPECT_EQ(parseScene(two, "pair.toml", {"run.stop_scatter_distance=8.0"}).stop_when, StopWhen::Never);
  expectRefusal(two, {pair[0], "run.stop_scatter_distance=0"}, "run.stop_scatter_distance");
}
}  // namespace
