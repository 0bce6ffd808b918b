#include "analysis/pair_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace softpair::analysis {

namespace {
// Starts are given to a few digits (0.1h steps, whole a): compare them on a
// grid far finer than that, so that 0.30000000004 and 0.3 are one start.
long long key(double v) { return std::llround(v * 1e6); }
}  // namespace

double PairMapStatements::mapA(double la) const {
  const auto it = map_a_by_la.find(key(la));
  return it == map_a_by_la.end() ? map_a : it->second;
}

PairMapStatements summarisePairMap(const std::vector<DuctPairOutcome>& outcomes) {
  PairMapStatements s;
  // The map resolution: the one with the most runs (ties: the finer).
  std::map<long long, int> per_a;
  std::map<long long, std::map<long long, int>> per_la_a;
  for (const auto& o : outcomes) ++per_a[key(o.a)], ++per_la_a[key(o.la)][key(o.a)];
  int most = 0;
  for (const auto& [a, n] : per_a)
    if (n >= most) most = n, s.map_a = double(a) * 1e-6;
  for (const auto& [la, m] : per_la_a) {
    int best = 0;
    for (const auto& [a, n] : m)
      if (n >= best) best = n, s.map_a_by_la[la] = double(a) * 1e-6;
  }

  std::map<std::tuple<long long, long long, long long>, PairMapCell> cells;
  std::map<long long, PairMapLa> las;
  std::map<std::tuple<long long, long long, long long, long long>, PairMapLine> lines;
  // La, dx0, z0_lead, z0_lag and the settle criterion (speed, window): a
  // start's resolution variants are compared under one criterion.
  using Start = std::tuple<long long, long long, long long, long long, long long, long long>;
  std::map<Start, std::vector<const DuctPairOutcome*>> by_start;
  std::map<std::tuple<long long, long long, long long, long long>, const DuctPairOutcome*> at_map;  // start -> outcome at map_a
  for (const auto& o : outcomes) {
    const PairType t = o.c.type;
    const bool cap = isCapture(t);
    s.undecided += !o.c.decided;
    auto& c = cells[{key(o.a), key(o.la), key(o.dx0_a)}];
    c.la = o.la, c.dx0_a = o.dx0_a, c.a = o.a;
    ++c.runs;
    c.failed += o.failed;
    c.decided += o.c.decided;
    c.captures += cap && o.c.decided;
    c.stable += o.c.stability == PairStability::Stable;
    c.partially_stable += o.c.stability == PairStability::PartiallyStable;
    ++c.by_type[std::size_t(index(t))];
    auto& ln = lines[{key(o.a), key(o.la), key(o.dx0_a), key(o.z0_lead_h)}];
    if (ln.runs++ == 0) {
      ln.la = o.la, ln.dx0_a = o.dx0_a, ln.z0_lead_h = o.z0_lead_h, ln.a = o.a;
      ln.stable_dx_min_a = ln.partial_dx_min_a = INFINITY;
      ln.stable_dx_max_a = ln.partial_dx_max_a = -INFINITY;
    }
    if (o.c.stability == PairStability::Stable) {
      ++ln.stable;
      ln.stable_dx_min_a = std::min(ln.stable_dx_min_a, std::fabs(o.c.dx_eq_a));
      ln.stable_dx_max_a = std::max(ln.stable_dx_max_a, std::fabs(o.c.dx_eq_a));
    } else if (o.c.stability == PairStability::PartiallyStable) {
      ++ln.partially_stable;
      ln.partial_dx_min_a = std::min(ln.partial_dx_min_a, o.c.tail_dx_min_a);
      ln.partial_dx_max_a = std::max(ln.partial_dx_max_a, o.c.tail_dx_max_a);
    }
    by_start[{key(o.la), key(o.dx0_a), key(o.z0_lead_h), key(o.z0_lag_h), key(o.settle_speed_a), key(o.settle_window)}]
        .push_back(&o);
    if (key(o.a) != key(s.mapA(o.la))) continue;
    at_map[{key(o.la), key(o.dx0_a), key(o.z0_lead_h), key(o.z0_lag_h)}] = &o;
    auto& l = las[key(o.la)];
    l.la = o.la;
    ++l.runs;
    l.decided += o.c.decided;
    l.captures += cap && o.c.decided;
    l.swap_capture += t == PairType::SwapCapture;
    l.pass_capture += t == PairType::PassCapture;
    l.partially_stable += o.c.stability == PairStability::PartiallyStable;
    l.captures_opposite_sides += cap && o.c.decided && o.z0_lead_h * o.z0_lag_h < 0;
  }
  for (auto& [k, c] : cells) {
    c.capture_fraction = c.decided ? double(c.captures) / c.decided : NAN;
    s.cells.push_back(c);
  }
  // Mirror symmetry in z0_lag at the map resolution.
  for (const auto& [k, o] : at_map) {
    const auto& [la, dx0, zl, zg] = k;
    if (zg <= 0) continue;
    const auto m = at_map.find({la, dx0, zl, -zg});
    if (m == at_map.end() || !o->c.decided || !m->second->c.decided) continue;
    auto& l = las[la];
    ++l.mirror_pairs;
    l.mirror_alike += isCapture(o->c.type) == isCapture(m->second->c.type);
  }
  for (auto& [k, l] : las) {
    l.opposite_side_fraction = l.captures ? double(l.captures_opposite_sides) / l.captures : NAN;
    l.mirror_symmetry = l.mirror_pairs ? double(l.mirror_alike) / l.mirror_pairs : NAN;
    s.la.push_back(l);
  }
  for (auto& [k, l] : lines) {
    if (!l.stable) l.stable_dx_min_a = l.stable_dx_max_a = NAN;
    if (!l.partially_stable) l.partial_dx_min_a = l.partial_dx_max_a = NAN;
    s.lines.push_back(l);
  }
  for (auto& [k, v] : by_start) {
    // resolution variants: a first, then the Mach number (a lower one is finer in time)
    std::map<std::pair<long long, long long>, const DuctPairOutcome*> by_a;
    for (const auto* o : v) by_a[{key(o->a), -key(o->mach)}] = o;
    if (by_a.size() < 2) continue;
    PairConvergence c;
    const DuctPairOutcome* finest = by_a.rbegin()->second;
    c.la = finest->la, c.dx0_a = finest->dx0_a, c.z0_lead_h = finest->z0_lead_h, c.z0_lag_h = finest->z0_lag_h;
    c.settle_speed_a = finest->settle_speed_a, c.settle_window = finest->settle_window;
    bool seen_map = false;
    for (const auto& [ka, o] : by_a) {
      c.a.push_back(o->a);
      c.mach.push_back(o->mach);
      c.names.push_back(o->name);
      c.type.push_back(o->c.type);
      c.stability.push_back(o->c.stability);
      c.type_kept = c.type_kept && o->c.type == finest->c.type;
      c.stability_kept = c.stability_kept && o->c.stability == finest->c.stability;
      const long long at = key(o->a), map = key(s.mapA(o->la));
      if (at >= map) {
        c.type_kept_from_map = c.type_kept_from_map && o->c.type == finest->c.type;
        c.judged = c.judged && o->c.decided;
      }
      // Finer than the map: a larger a, or the map's a at a lower Mach number
      // (by_a lists one a's runs from the highest Mach down: the first is the tier's).
      if (at == map) c.has_finer = c.has_finer || seen_map, seen_map = true;
      if (at > map) c.has_finer = true;
    }
    c.type_kept_from_map = c.type_kept_from_map && c.has_finer && c.judged;
    s.undecided_finer += c.has_finer && !c.judged;
    s.with_finer += c.has_finer && c.judged;
    s.kept_type_from_map += c.type_kept_from_map;
    s.kept_type += c.type_kept;
    s.kept_stability += c.stability_kept;
    s.convergence.push_back(c);
  }

  // Trends at the map resolution, each over the starts its compared panels
  // share (decided in all of them): like with like, on a partial map too.
  auto non_increasing = [](const std::vector<std::pair<double, double>>& v) {
    double prev = INFINITY;
    for (const auto& [k, x] : v) {
      if (x > prev) return false;
      prev = x;
    }
    return true;
  };
  using Panel = std::map<std::pair<long long, long long>, const DuctPairOutcome*>;  // (z0_lead, z0_lag) -> outcome
  std::map<long long, std::map<long long, Panel>> by_dx0_la, by_la_dx0;  // decided outcomes at the map resolution
  for (const auto& [k, o] : at_map) {
    if (!o->c.decided) continue;
    const auto& [la, dx0, zl, zg] = k;
    by_dx0_la[dx0][la][{zl, zg}] = o;
    by_la_dx0[la][dx0][{zl, zg}] = o;
  }
  // The starts decided in every panel of `group`, and each panel's capture fraction over them.
  auto compare = [&](long long group, const std::map<long long, Panel>& panels, int& total) {
    PairMapStatements::Compared c;
    c.group = double(group) * 1e-6;
    if (panels.size() < 2) return c;
    std::vector<std::pair<long long, long long>> common;
    for (const auto& [start, o] : panels.begin()->second) {
      bool everywhere = true;
      for (const auto& [k, p] : panels) everywhere = everywhere && p.count(start);
      if (everywhere) common.push_back(start);
    }
    c.starts = int(common.size());
    if (common.empty()) return c;
    total += c.starts;
    for (const auto& [k, p] : panels) {
      int caps = 0;
      for (const auto& st : common) caps += isCapture(p.at(st)->c.type);
      c.values.emplace_back(double(k) * 1e-6, double(caps) / double(common.size()));
    }
    return c;
  };
  for (const auto& [dx0, panels] : by_dx0_la) {
    auto c = compare(dx0, panels, s.la_trend_starts);
    if (!c.starts) continue;
    s.capture_falls_with_la = s.capture_falls_with_la && non_increasing(c.values);
    s.la_trend.push_back(c);
  }
  for (const auto& [la, panels] : by_la_dx0) {
    auto c = compare(la, panels, s.dx0_trend_starts);
    if (!c.starts) continue;
    s.capture_falls_with_dx0 = s.capture_falls_with_dx0 && non_increasing(c.values);
    s.dx0_trend.push_back(c);
  }
  // The new types and the mirror symmetry over the (dx0, start)s decided at every La.
  std::map<std::tuple<long long, long long, long long>, int> seen;  // (dx0, z0_lead, z0_lag) -> how many La
  for (const auto& [la, panels] : by_la_dx0)
    for (const auto& [dx0, p] : panels)
      for (const auto& [start, o] : p) ++seen[{dx0, start.first, start.second}];
  const int n_la = int(by_la_dx0.size());
  if (n_la >= 2) {
    for (const auto& [k, n] : seen) s.new_types_starts += n == n_la;
    const auto common = [&](long long dx0, long long zl, long long zg) {
      const auto it = seen.find({dx0, zl, zg});
      return it != seen.end() && it->second == n_la;
    };
    for (const auto& [la, panels] : by_la_dx0) {
      int count = 0, pairs = 0, alike = 0;
      for (const auto& [dx0, p] : panels)
        for (const auto& [start, o] : p) {
          if (!common(dx0, start.first, start.second)) continue;
          count += o->c.type == PairType::SwapCapture || o->c.type == PairType::PassCapture;
          if (start.second <= 0) continue;
          const auto m = p.find({start.first, -start.second});
          if (m == p.end() || !common(dx0, start.first, -start.second)) continue;
          ++pairs;
          alike += isCapture(o->c.type) == isCapture(m->second->c.type);
        }
      s.new_types_common.emplace_back(double(la) * 1e-6, count);
      if (pairs) s.symmetry_common.emplace_back(double(la) * 1e-6, double(alike) / pairs);
      s.symmetry_mirror_pairs = pairs;  // the same pairs at every La
    }
    s.new_types_fall_with_la = non_increasing({s.new_types_common.begin(), s.new_types_common.end()});
    s.symmetry_grows_as_la_falls = non_increasing(s.symmetry_common);
  }
  int partial_below = 0, partial_above = 0;
  for (const auto& l : s.la) (l.la < 100 ? partial_below : partial_above) += l.partially_stable;
  s.partially_stable_only_below_100 = partial_above == 0 && partial_below > 0;
  return s;
}

}  // namespace softpair::analysis
