#include "scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml.hpp>

#include "analysis/duct_flow.hpp"
#include "membrane/mesh.hpp"

namespace softpair::scene {

namespace {

using Table = toml::table;

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw std::invalid_argument("scene key '" + key + "': " + what);
}

void onlyKeys(const Table& t, const std::string& section, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : t)
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      bad(section.empty() ? k : section + "." + k, "unknown key (allowed: " + list + ")");
    }
}

const Table& section(const Table& root, const std::string& name, bool required) {
  static const Table empty;
  const auto it = root.find(name);
  if (it == root.end()) {
    if (required) bad(name, "missing section [" + name + "]");
    return empty;
  }
  if (!it->second.is_table()) bad(name, "must be a table [" + name + "]");
  return it->second.as_table();
}

double number(const Table& t, const std::string& sec, const std::string& key, double fallback, bool required,
              double lo, double hi, bool lo_open = false) {
  const std::string full = sec + "." + key;
  const auto it = t.find(key);
  if (it == t.end()) {
    if (required) bad(full, "missing");
    return fallback;
  }
  double v;
  if (it->second.is_floating()) v = it->second.as_floating();
  else if (it->second.is_integer()) v = double(it->second.as_integer());
  else bad(full, "must be a number");
  if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo)) {
    std::ostringstream o;
    o << "value " << v << " outside " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    bad(full, o.str());
  }
  return v;
}

bool flag(const Table& t, const std::string& sec, const std::string& key, bool fallback) {
  const auto it = t.find(key);
  if (it == t.end()) return fallback;
  if (!it->second.is_boolean()) bad(sec + "." + key, "must be true or false");
  return it->second.as_boolean();
}

std::string text(const Table& t, const std::string& sec, const std::string& key, const std::string& fallback,
                 const std::set<std::string>& choices) {
  const std::string full = sec + "." + key;
  const auto it = t.find(key);
  if (it == t.end()) return fallback;
  if (!it->second.is_string()) bad(full, "must be a string");
  const std::string v = it->second.as_string();
  if (!choices.count(v)) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    bad(full, "'" + v + "' is not one of " + list);
  }
  return v;
}

std::array<double, 3> triple(const Table& t, const std::string& sec, const std::string& key,
                             const std::array<double, 3>& fallback, double lo, double hi) {
  const std::string full = sec + "." + key;
  const auto it = t.find(key);
  if (it == t.end()) return fallback;
  if (!it->second.is_array() || it->second.as_array().size() != 3) bad(full, "must be an array of 3 numbers");
  std::array<double, 3> r;
  for (int d = 0; d < 3; ++d) {
    const auto& e = it->second.as_array()[d];
    if (e.is_floating()) r[d] = e.as_floating();
    else if (e.is_integer()) r[d] = double(e.as_integer());
    else bad(full, "must be an array of 3 numbers");
    if (!std::isfinite(r[d]) || r[d] < lo || r[d] > hi) bad(full, "component outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return r;
}

// "section.key=value" or "capsule.N.key=value", value in TOML syntax.
void applyOverride(toml::value& root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set '" + spec + "': expected key=value");
  const std::string path = spec.substr(0, eq), value = spec.substr(eq + 1);
  toml::value parsed;
  try {
    std::istringstream in("v = " + value);
    parsed = toml::find(toml::parse(in, "--set"), "v");
  } catch (const std::exception&) {
    throw std::invalid_argument("--set '" + spec + "': value is not valid TOML (strings need quotes)");
  }
  std::vector<std::string> parts;
  std::stringstream ps(path);
  for (std::string p; std::getline(ps, p, '.');) parts.push_back(p);
  if (parts.size() == 3 && parts[0] == "capsule") {
    auto& caps = root.as_table()["capsule"];
    // capsule.*.key: every capsule (a tier's mesh, shared by scenes with one and two capsules)
    if (parts[1] == "*") {
      if (!caps.is_array() || caps.as_array().empty()) throw std::invalid_argument("--set '" + spec + "': no capsules");
      for (auto& c : caps.as_array()) c.as_table()[parts[2]] = parsed;
      return;
    }
    std::size_t n;
    try {
      n = std::stoul(parts[1]);
    } catch (const std::exception&) {
      throw std::invalid_argument("--set '" + spec + "': capsule index must be a number");
    }
    if (!caps.is_array() || n >= caps.as_array().size())
      throw std::invalid_argument("--set '" + spec + "': no capsule " + parts[1]);
    caps.as_array()[n].as_table()[parts[2]] = parsed;
    return;
  }
  if (parts.size() != 2) throw std::invalid_argument("--set '" + spec + "': key must be section.key, capsule.N.key or capsule.*.key");
  auto& sec = root.as_table()[parts[0]];
  if (!sec.is_table()) sec = toml::table{};
  sec.as_table()[parts[1]] = parsed;
}

}  // namespace

// The flow's velocity scale per unit viscosity: the wall speed (shear,
// eq. 4 with gamma_dot = 2 u_w / L) or U_max (duct, eq. 5).
static double velocityPerViscosity(const Scene& s) {
  const double nz = double(std::lround(s.box[2] * s.a));
  if (s.kind == Kind::Shear) return 0.5 * nz * s.reynolds / (s.a * s.a);
  const double ny = double(std::lround(s.box[1] * s.a));
  return s.reynolds / (0.5 * (s.reference_length == "h" ? nz : ny));
}

Scene parseScene(const std::string& source, const std::string& name, const std::vector<std::string>& overrides) {
  toml::value root;
  try {
    std::istringstream in(source);
    root = toml::parse(in, name);
  } catch (const toml::syntax_error& e) {
    std::string msg = e.what();
    throw std::invalid_argument("scene " + name + ": TOML syntax error: " + msg.substr(0, msg.find('\n')));
  }
  for (const auto& o : overrides) applyOverride(root, o);
  const Table& t = root.as_table();
  onlyKeys(t, "", {"scene", "flow", "box", "numerics", "capsule", "run"});
  Scene s;
  s.name = name;
  s.source = source;

  const Table& sc = section(t, "scene", true);
  onlyKeys(sc, "scene", {"kind", "title"});
  if (const auto it = sc.find("title"); it != sc.end() && !it->second.is_string()) bad("scene.title", "must be a string");
  s.kind = text(sc, "scene", "kind", "", {"shear", "duct"}) == "duct" ? Kind::Duct : Kind::Shear;
  if (sc.find("kind") == sc.end()) bad("scene.kind", "missing (shear or duct)");

  const Table& fl = section(t, "flow", true);
  if (s.kind == Kind::Shear) {
    onlyKeys(fl, "flow", {"Re_p"});
    s.reynolds = number(fl, "flow", "Re_p", 0, true, 0, 100, true);
  } else {
    onlyKeys(fl, "flow", {"Re_c", "reference_length"});
    s.reynolds = number(fl, "flow", "Re_c", 0, true, 0, 1000, true);
    s.reference_length = text(fl, "flow", "reference_length", "h", {"h", "w"});
  }

  const Table& bx = section(t, "box", true);
  onlyKeys(bx, "box", {"size"});
  if (bx.find("size") == bx.end()) bad("box.size", "missing ([x, y, z] in units of a)");
  s.box = triple(bx, "box", "size", s.box, 0.1, 1e4);

  const Table& nm = section(t, "numerics", false);
  onlyKeys(nm, "numerics", {"a", "tau", "collision", "precision", "kernel", "trt_magic", "max_mach",
                                   "wall_repulsion", "symmetry", "hydrodynamic_radius_correction", "inverted_elements"});
  s.a = number(nm, "numerics", "a", 8, false, 2, 256);
  s.fluid.tau = number(nm, "numerics", "tau", 1.0, false, 0.5, 100, true);
  s.fluid.collision = lattice::parseCollision(text(nm, "numerics", "collision", "bgk", {"bgk", "trt"}));
  s.fluid.precision = lattice::parsePrecision(text(nm, "numerics", "precision", "fp64", {"fp64", "fp32"}));
  s.fluid.trt_magic = number(nm, "numerics", "trt_magic", 3.0 / 16, false, 0, 10, true);
  s.kernel = coupling::parseKernel(text(nm, "numerics", "kernel", "3pt", {"2pt", "3pt", "4pt"}));
  s.wall_repulsion = flag(nm, "numerics", "wall_repulsion", false);
  s.symmetry_y = text(nm, "numerics", "symmetry", "none", {"none", "y"}) == "y";
  s.count_inverted_elements = text(nm, "numerics", "inverted_elements", "fail", {"fail", "count"}) == "count";
  // The IB widens a capsule by about half a lattice spacing (3-point kernel:
  // validation/capsule_shear/radius/README.md); a correction beyond the 4-point
  // kernel's half-width (2 dx) or a fifth of a is no correction but a new radius.
  s.radius_correction = number(nm, "numerics", "hydrodynamic_radius_correction", 0, false, 0, 2);
  if (s.radius_correction > 0.2 * s.a)
    bad("numerics.hydrodynamic_radius_correction",
        "value " + std::to_string(s.radius_correction) + " dx exceeds a/5 = " + std::to_string(0.2 * s.a) + " dx");
  // max_mach: tau becomes an upper bound, lowered so that the flow's velocity
  // scale stays at Ma <= max_mach. At fixed Re the velocity scale grows as 1/a,
  // so reduced resolutions keep the paper's Mach number instead of raising it.
  s.max_mach = number(nm, "numerics", "max_mach", 0, false, 0, 0.3, true);
  if (s.max_mach > 0) {
    const double nu_limit = s.max_mach * std::sqrt(lattice::cs2) / velocityPerViscosity(s);
    const double tau_limit = 0.5 + nu_limit / lattice::cs2;
    if (tau_limit - 0.5 < 0.01)
      bad("numerics.max_mach", "needs tau = " + std::to_string(tau_limit) + ", too close to 1/2; raise numerics.a");
    s.fluid.tau = std::min(s.fluid.tau, tau_limit);
  }

  const auto capsIt = t.find("capsule");
  if (capsIt != t.end()) {
    if (!capsIt->second.is_array()) bad("capsule", "must be an array of tables [[capsule]]");
    int k = 0;
    for (const auto& cv : capsIt->second.as_array()) {
      const std::string sec = "capsule." + std::to_string(k++);
      if (!cv.is_table()) bad(sec, "must be a table");
      const Table& c = cv.as_table();
      const std::string group = s.kind == Kind::Shear ? "Ca" : "La";
      onlyKeys(c, sec, {"law", group, "kappa_alpha", "kappa_b", "kappa_v", "faces", "position"});
      CapsuleSpec cs;
      cs.law = membrane::parseLawKind(text(c, sec, "law", "skalak", {"skalak", "neo-hookean"}));
      cs.softness = number(c, sec, group, 0, true, 0, 1e6, true);
      cs.kappa_alpha = number(c, sec, "kappa_alpha", 2, false, 0, 1e3);
      if (cs.law == membrane::LawKind::NeoHookean && c.find("kappa_alpha") != c.end())
        bad(sec + ".kappa_alpha", "not defined for the neo-Hookean law");
      cs.kappa_b = number(c, sec, "kappa_b", 0, false, 0, 10);
      cs.kappa_v = number(c, sec, "kappa_v", 0, false, 0, 1e4);
      const double faces = number(c, sec, "faces", 1280, false, 20, 20 * 4096);
      int level = 0;
      while (20.0 * std::pow(4.0, level) < faces) ++level;
      if (20.0 * std::pow(4.0, level) != faces) bad(sec + ".faces", "must be 20*4^k (320, 1280, 5120, 20480, ...)");
      cs.faces = int(faces);
      cs.position = triple(c, sec, "position", cs.position, -1e4, 1e4);
      s.capsules.push_back(cs);
    }
  }

  const Table& rn = section(t, "run", true);
  const std::string unit = s.kind == Kind::Shear ? "strain" : "advection_times";
  onlyKeys(rn, "run", {unit, "steps", "output_every", "snapshot_every", "mesh_every", "stop_when", "stop_window", "stop_speed",
                       "stop_scatter_distance", "interaction_range"});
  const bool by_steps = rn.find("steps") != rn.end();
  if (by_steps && rn.find(unit) != rn.end()) bad("run.steps", "give either run." + unit + " or run.steps, not both");
  if (by_steps) {
    const auto& v = rn.at("steps");
    if (!v.is_integer() || v.as_integer() < 1) bad("run.steps", "must be a positive integer");
    s.run_steps = long(v.as_integer());
  }
  s.run_length = number(rn, "run", unit, 1, !by_steps, 0, 1e7, true);
  s.output_every = number(rn, "run", "output_every", s.run_length / 100, false, 0, 1e7, true);
  s.snapshot_every = number(rn, "run", "snapshot_every", 0, false, 0, 1e7);
  s.mesh_every = number(rn, "run", "mesh_every", 0, false, 0, 1e7);
  if (s.mesh_every > 0) {
    const double k = s.mesh_every / s.output_every;
    if (std::fabs(k - std::round(k)) > 1e-9 * k || std::round(k) < 1)
      bad("run.mesh_every", "must be a whole multiple of run.output_every (" + std::to_string(s.output_every) + ")");
  }
  const std::string stop = text(rn, "run", "stop_when", "never", {"never", "lateral_equilibrium", "pair_decided"});
  s.stop_when = stop == "lateral_equilibrium" ? StopWhen::LateralEquilibrium
                : stop == "pair_decided"      ? StopWhen::PairDecided
                                              : StopWhen::Never;
  if (s.stop_when != StopWhen::Never && s.kind != Kind::Duct) bad("run.stop_when", stop + " needs a duct scene");
  if (s.stop_when == StopWhen::PairDecided && s.capsules.size() != 2)
    bad("run.stop_when", "pair_decided needs exactly two capsules, the scene has " + std::to_string(s.capsules.size()));
  s.stop_window = number(rn, "run", "stop_window", 50, false, 0, 1e7, true);
  s.stop_speed = number(rn, "run", "stop_speed", 1e-4, false, 0, 1, true);
  if (s.stop_when != StopWhen::Never && s.stop_window < 2 * s.output_every)
    bad("run.stop_window", "must span at least two outputs (run.output_every)");
  s.stop_scatter_distance = number(rn, "run", "stop_scatter_distance", 10, false, 0, 1e4, true);
  if (s.stop_when == StopWhen::PairDecided && !(s.stop_scatter_distance < 0.5 * s.box[0]))
    bad("run.stop_scatter_distance", "must be below half the box length (" + std::to_string(0.5 * s.box[0]) +
                                         " a): farther, the nearest image is the partner's other side");
  s.interaction_range_h = number(rn, "run", "interaction_range", 2, false, 0, 1e4, true);
  if (s.stop_when == StopWhen::PairDecided && !(s.interaction_range_h * 0.5 * s.box[2] < s.stop_scatter_distance))
    bad("run.interaction_range", "(units of h) must lie below run.stop_scatter_distance (" +
                                     std::to_string(s.stop_scatter_distance / (0.5 * s.box[2])) + " h)");
  return s;
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read scene file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScene(ss.str(), path, overrides);
}

boundary::Box latticeBox(const Scene& s, const Derived& d) {
  boundary::Box b = boundary::periodicBox(d.lattice[0], d.lattice[1], d.lattice[2]);
  if (s.kind == Kind::Shear) {
    b.setWalls(2, {-d.wall_speed, 0, 0}, {d.wall_speed, 0, 0});
    if (s.symmetry_y) {
      // y periodic and mirror-symmetric about y = 0: then also about L_y/2.
      b.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
      b.setFace(1, boundary::High, boundary::FaceKind::Symmetry);
    }
  } else {
    b.setWalls(1);
    b.setWalls(2);
    if (s.symmetry_y) b.setFace(1, boundary::Low, boundary::FaceKind::Symmetry);
  }
  return b;
}

Derived derive(const Scene& s) {
  Derived d;
  for (int a = 0; a < 3; ++a) {
    d.nodes[a] = std::lround(s.box[a] * s.a);
    if (d.nodes[a] < 4) bad("box.size", "gives fewer than 4 nodes along " + std::string(boundary::axisName(a)));
  }
  d.lattice = d.nodes;
  for (int a = 0; a < 3; ++a) d.centre[a] = 0.5 * double(d.nodes[a] - 1);
  if (s.symmetry_y) {
    // The mirror plane lies half-way between nodes (-1/2 in lattice
    // coordinates): the full box needs an even node count across y.
    if (d.nodes[1] % 2 != 0)
      bad("numerics.symmetry", "needs an even number of nodes across y, box.size gives " + std::to_string(d.nodes[1]));
    d.lattice[1] = d.nodes[1] / 2;
    d.centre[1] = -0.5;
    for (std::size_t k = 0; k < s.capsules.size(); ++k)
      if (s.capsules[k].position[1] != 0.0)
        bad("capsule." + std::to_string(k) + ".position",
            "y = " + std::to_string(s.capsules[k].position[1]) +
                " is off the symmetry plane y = 0 (numerics.symmetry = \"y\" needs every capsule centred on it)");
    if (s.capsules.size() > 0 && d.lattice[1] < 2)
      bad("numerics.symmetry", "leaves fewer than 2 nodes across y");
  }
  d.nu = s.fluid.viscosity();
  if (s.fluid.tau - 0.5 < 0.01) bad("numerics.tau", "tau - 1/2 < 0.01: BGK/TRT are unstable this close to 1/2");
  if (s.fluid.tau - 0.5 < 0.05) d.warnings.push_back("tau - 1/2 < 0.05: expect oscillations at high Ma");
  if (s.kind == Kind::Shear) {
    d.gamma_dot = s.reynolds * d.nu / (s.a * s.a);  // eq. (4)
    d.wall_speed = 0.5 * d.gamma_dot * d.nodes[2];
    d.u_max = d.wall_speed;
    d.time_unit_steps = 1 / d.gamma_dot;
  } else {
    const double h = 0.5 * d.nodes[2], w = 0.5 * d.nodes[1];
    const double ell = s.reference_length == "h" ? h : w;
    d.u_max = s.reynolds * d.nu / ell;  // eq. (5) with the named length
    const double bs = std::min(h, w), bl = std::max(h, w);
    d.body_force = d.u_max / analysis::rectangularDuctVelocity(0, 0, bs, bl, 1.0, d.nu);
    d.time_unit_steps = s.a / d.u_max;  // t_ad, eq. (8)
  }
  d.mach = d.u_max / std::sqrt(lattice::cs2);
  if (d.mach > 0.3) bad(s.kind == Kind::Shear ? "flow.Re_p" : "flow.Re_c",
                        "gives Ma = " + std::to_string(d.mach) + " > 0.3 (hard limit); lower it or raise numerics.a");
  if (d.mach > 0.1) d.warnings.push_back("Ma = " + std::to_string(d.mach) + " > 0.1: compressibility errors of order Ma^2");
  d.total_steps = s.run_steps > 0 ? s.run_steps : std::lround(s.run_length * d.time_unit_steps);
  d.output_steps = std::max(1L, std::lround(s.output_every * d.time_unit_steps));
  if (s.snapshot_every > 0) d.snapshot_outputs = std::max(1L, std::lround(s.snapshot_every / s.output_every));
  if (s.mesh_every > 0) d.mesh_outputs = std::lround(s.mesh_every / s.output_every);
  // Capsules: moduli, mesh size, clearance from walls and from each other.
  const double R = coupling::supportRadius(s.kernel);
  for (std::size_t k = 0; k < s.capsules.size(); ++k) {
    const auto& c = s.capsules[k];
    const std::string key = "capsule." + std::to_string(k);
    const double ks = s.kind == Kind::Shear ? d.nu * d.gamma_dot * s.a / c.softness  // eq. (6), rho = 1
                                            : c.softness * d.nu * d.nu / s.a;         // eq. (7)
    d.kappa_s.push_back(ks);
    d.kappa_b.push_back(c.kappa_b * ks * s.a * s.a);
    d.kappa_v.push_back(c.kappa_v * ks / s.a);
    int level = 0;
    while (20 * (1 << (2 * level)) < c.faces) ++level;
    d.mesh_edge.push_back(membrane::meanEdgeLength(membrane::icosphere(level, s.meshRadius())));
    if (d.mesh_edge.back() > 2.0) bad(key + ".faces", "mesh edges " + std::to_string(d.mesh_edge.back()) + " dx > 2 dx: the IB leaks; use more faces");
    if (d.mesh_edge.back() > 1.3 || d.mesh_edge.back() < 0.35)
      d.warnings.push_back(key + ": mean mesh edge " + std::to_string(d.mesh_edge.back()) + " dx outside [0.35, 1.3]");
    // walls: z for shear; y and z for the duct
    for (int a = (s.kind == Kind::Shear ? 2 : 1); a < 3; ++a) {
      const double half = 0.5 * d.nodes[a];  // wall at +-half from the centre
      const double gap = half - (std::fabs(c.position[a]) + 1) * s.a;
      if (gap < R) bad(key + ".position", "capsule comes within " + std::to_string(gap) + " dx of the " +
                                              boundary::axisName(a) + " wall (needs >= the kernel half-width " +
                                              std::to_string(R) + ")");
    }
    for (std::size_t j = 0; j < k; ++j) {
      double dist = 0;
      for (int a = 0; a < 3; ++a) dist += std::pow((c.position[a] - s.capsules[j].position[a]) * s.a, 2);
      if (std::sqrt(dist) < 2 * s.a + 1)
        bad(key + ".position", "overlaps capsule " + std::to_string(j) + " (centres closer than 2a + 1 dx)");
    }
  }
  // Periodic images: a capsule must not meet its own image.
  for (int a = 0; a < 3; ++a)
    if (!s.capsules.empty() && d.nodes[a] < 2 * s.a + 2 * R + 1 && !(a == 2 || (s.kind == Kind::Duct && a == 1)))
      bad("box.size", std::string("too short along ") + boundary::axisName(a) + " for a capsule and its periodic image");
  const double per_node = (s.fluid.precision == lattice::Precision::FP64 ? 8.0 : 4.0) *
                          (lattice::Q + (s.capsules.empty() ? 0 : 3));
  d.memory_bytes = per_node * double(d.lattice[0] + 2) * double(d.lattice[1] + 2) * double(d.lattice[2] + 2);
  return d;
}

std::string Derived::describe(const Scene& s) const {
  std::ostringstream o;
  o.precision(6);
  o << "scene " << s.name << " (" << (s.kind == Kind::Shear ? "shear" : "duct") << ")\n"
    << "  lattice     " << lattice[0] << " x " << lattice[1] << " x " << lattice[2] << " nodes"
    << (s.symmetry_y ? " (half of y >= 0, mirror plane at y = 0; whole box " + std::to_string(nodes[0]) + " x " +
                           std::to_string(nodes[1]) + " x " + std::to_string(nodes[2]) + ")"
                     : std::string())
    << ", a = " << s.a
    << " dx, tau = " << s.fluid.tau << " (nu = " << nu << "), " << lattice::name(s.fluid.collision) << ", "
    << lattice::name(s.fluid.precision) << ", IB kernel " << coupling::name(s.kernel)
    << (s.wall_repulsion ? ", wall repulsion" : "")
    << (s.count_inverted_elements ? ", inverted membrane elements counted (not fatal)" : "") << "\n";
  if (s.radius_correction > 0)
    o << "  radius      meshes at a - " << s.radius_correction << " = " << s.meshRadius()
      << " dx (hydrodynamic radius correction; Ca, La, kappa_b on the nominal a)\n";
  if (s.max_mach > 0) o << "  tau         capped so that Ma <= max_mach = " << s.max_mach << "\n";
  if (s.kind == Kind::Shear)
    o << "  flow        Re_p = " << s.reynolds << ": gamma_dot = " << gamma_dot << ", walls at +-" << wall_speed << "\n";
  else
    o << "  flow        Re_c = " << s.reynolds << " (l = " << s.reference_length << "): U_max = " << u_max
      << ", body force = " << body_force << "\n";
  o << "  Mach        " << mach << "\n"
    << "  time        " << time_unit_steps << " steps per " << (s.kind == Kind::Shear ? "strain unit" : "advection time")
    << "; run " << total_steps << " steps, output every " << output_steps << "\n";
  for (std::size_t k = 0; k < kappa_s.size(); ++k)
    o << "  capsule " << k << "   kappa_s = " << kappa_s[k] << ", kappa_b = " << kappa_b[k]
      << (kappa_v[k] > 0 ? ", kappa_v = " + std::to_string(kappa_v[k]) : "") << ", " << s.capsules[k].faces
      << " faces, mean edge " << mesh_edge[k] << " dx\n";
  o << "  memory      " << memory_bytes / 1e9 << " GB\n"
    << "  cost        " << latticeNodes() * double(total_steps) / 1e12 << " x 10^12 node updates\n";
  for (const auto& w : warnings) o << "  warning     " << w << "\n";
  return o.str();
}

}  // namespace softpair::scene
