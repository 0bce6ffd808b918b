#include "run/sweep.hpp"

#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <toml.hpp>

#include "io/hdf5_series.hpp"
#include "io/json.hpp"
#include "run/run_record.hpp"
#include "run/scene_run.hpp"
#include "scene/scene.hpp"

extern char** environ;

namespace softpair::run {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_sweep_stop = 0;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// --- the sweep file -------------------------------------------------------

struct Reader {
  std::string file;
  [[noreturn]] void bad(const std::string& key, const std::string& what) const {
    throw std::invalid_argument("sweep " + file + ": key '" + key + "': " + what);
  }
  void onlyKeys(const toml::table& t, const std::string& where, const std::set<std::string>& allowed) const {
    for (const auto& [k, v] : t)
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        bad(where.empty() ? k : where + "." + k, "unknown key (allowed: " + list + ")");
      }
  }
  // Strings as they are, numbers in their shortest exact form (0.575, not 0.57499999999999996).
  std::string scalar(const toml::value& v, const std::string& key) const {
    if (v.is_string()) return v.as_string();
    char b[64];
    if (v.is_integer()) return std::to_string(v.as_integer());
    if (v.is_floating()) {
      const auto r = std::to_chars(b, b + sizeof b, v.as_floating());
      return std::string(b, r.ptr);
    }
    bad(key, "must be a string or a number");
  }
  std::string str(const toml::table& t, const std::string& where, const std::string& key, bool required) const {
    const auto it = t.find(key);
    const std::string full = where.empty() ? key : where + "." + key;
    if (it == t.end()) {
      if (required) bad(full, "missing");
      return {};
    }
    if (!it->second.is_string()) bad(full, "must be a string");
    return it->second.as_string();
  }
  std::vector<std::string> strings(const toml::value& v, const std::string& key) const {
    if (!v.is_array()) bad(key, "must be an array of strings");
    std::vector<std::string> o;
    for (const auto& e : v.as_array()) {
      if (!e.is_string()) bad(key, "must be an array of strings");
      o.push_back(e.as_string());
    }
    return o;
  }
};

void checkName(const Reader& r, const std::string& key, const std::string& name) {
  const bool safe = !name.empty() && name != "." && name != ".." && name[0] != '.' &&
                    std::all_of(name.begin(), name.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '+' || c == '=';
                    });
  if (!safe) r.bad(key, "run name '" + name + "' must be letters, digits and _ - . + = (it names a directory)");
}

std::string substitute(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [k, v] : values)
    for (std::size_t at; (at = text.find("{" + k + "}")) != std::string::npos;) text.replace(at, k.size() + 2, v);
  return text;
}

void readProduct(const Reader& r, const toml::table& p, std::vector<SweepRow>& rows) {
  r.onlyKeys(p, "product", {"name", "axis", "exclude"});
  const std::string pattern = r.str(p, "product", "name", true);
  std::set<std::string> exclude;
  if (const auto it = p.find("exclude"); it != p.end())
    for (const auto& e : r.strings(it->second, "product.exclude")) exclude.insert(e);
  const auto it = p.find("axis");
  if (it == p.end() || !it->second.is_array() || it->second.as_array().empty())
    r.bad("product.axis", "missing: give one or more [[product.axis]] tables");
  struct Axis {
    std::string name;
    std::vector<std::string> values;
    std::vector<std::vector<std::string>> sets;  // per value
  };
  std::vector<Axis> axes;
  for (const auto& av : it->second.as_array()) {
    if (!av.is_table()) r.bad("product.axis", "must be tables [[product.axis]]");
    const auto& t = av.as_table();
    r.onlyKeys(t, "product.axis", {"name", "values", "set", "sets"});
    Axis a;
    a.name = r.str(t, "product.axis", "name", true);
    const std::string where = "product.axis." + a.name;
    const auto vs = t.find("values");
    if (vs == t.end() || !vs->second.is_array() || vs->second.as_array().empty())
      r.bad(where + ".values", "missing or empty (an array of strings or numbers)");
    for (const auto& v : vs->second.as_array()) a.values.push_back(r.scalar(v, where + ".values"));
    const auto set = t.find("set"), sets = t.find("sets");
    if ((set == t.end()) == (sets == t.end())) r.bad(where, "give exactly one of 'set' (templates with {" + a.name + "}) or 'sets' (one list per value)");
    if (set != t.end()) {
      const auto templates = r.strings(set->second, where + ".set");
      for (std::size_t i = 0; i < a.values.size(); ++i) a.sets.push_back(templates);  // substituted per row
    } else {
      if (!sets->second.is_array() || sets->second.as_array().size() != a.values.size())
        r.bad(where + ".sets", "must hold one array of overrides per value (" + std::to_string(a.values.size()) + ")");
      for (const auto& s : sets->second.as_array()) a.sets.push_back(r.strings(s, where + ".sets"));
    }
    axes.push_back(std::move(a));
  }
  // Rows in nesting order, the first axis outermost; overrides in axis order.
  std::vector<std::size_t> idx(axes.size(), 0);
  std::set<std::string> seen_excluded;
  for (;;) {
    std::map<std::string, std::string> values;
    for (std::size_t k = 0; k < axes.size(); ++k) values[axes[k].name] = axes[k].values[idx[k]];
    SweepRow row;
    row.name = substitute(pattern, values);
    if (exclude.count(row.name)) seen_excluded.insert(row.name);
    else {
      for (std::size_t k = 0; k < axes.size(); ++k)
        for (const auto& o : axes[k].sets[idx[k]]) row.overrides.push_back(substitute(o, values));
      rows.push_back(std::move(row));
    }
    std::size_t k = axes.size();
    while (k > 0 && ++idx[k - 1] == axes[k - 1].values.size()) idx[--k] = 0;
    if (k == 0) break;
  }
  for (const auto& e : exclude)
    if (!seen_excluded.count(e)) r.bad("product.exclude", "'" + e + "' is not a generated run name");
}

// Listed table file: one run a line, fields separated by tabs (an override
// may hold spaces): name<TAB>override<TAB>override...; '#' starts a comment line.
void readTable(const Reader& r, const std::string& path, std::vector<SweepRow>& rows) {
  std::ifstream in(path);
  if (!in) r.bad("table", "cannot read " + path);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '\t');)
      if (!x.empty()) f.push_back(x);
    SweepRow row{f.at(0), {f.begin() + 1, f.end()}, {}, {}};
    checkName(r, "table (" + path + " line " + std::to_string(line_no) + ")", row.name);
    rows.push_back(std::move(row));
  }
}

}  // namespace

const std::vector<std::string>& SweepSpec::tier(const std::string& name) const {
  for (const auto& [n, o] : tiers)
    if (n == name) return o;
  std::string list;
  for (const auto& [n, o] : tiers) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("sweep " + path + ": no tier '" + name + "' (tiers: " + list + ")");
}

SweepSpec loadSweep(const std::string& path) {
  Reader r{path};
  SweepSpec s;
  s.path = fs::absolute(path).lexically_normal().string();
  s.dir = fs::path(s.path).parent_path().string();
  toml::value root;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument("sweep " + path + ": cannot read the file");
    try {
      root = toml::parse(in, path);
    } catch (const toml::syntax_error& e) {
      const std::string msg = e.what();
      throw std::invalid_argument("sweep " + path + ": TOML syntax error: " + msg.substr(0, msg.find('\n')));
    }
  }
  const auto& t = root.as_table();
  r.onlyKeys(t, "", {"scene", "scenes", "tiers", "tier_rows", "default_tier", "results", "rows", "table", "product", "post"});
  const auto rel = [&](const std::string& p) { return (fs::path(s.dir) / p).lexically_normal().string(); };
  s.scene_path = rel(r.str(t, "", "scene", true));
  if (!fs::is_regular_file(s.scene_path)) r.bad("scene", "no scene file " + s.scene_path);
  s.scene_text = readText(s.scene_path);
  if (const auto sc = t.find("scenes"); sc != t.end()) {
    if (!sc->second.is_table()) r.bad("scenes", "must be a table of name = \"scene file\"");
    for (const auto& [name, v] : sc->second.as_table()) {
      if (!v.is_string()) r.bad("scenes." + name, "must be a scene file path");
      const std::string path = rel(v.as_string());
      if (!fs::is_regular_file(path)) r.bad("scenes." + name, "no scene file " + path);
      s.scenes[name] = {path, readText(path)};
    }
  }
  const auto tiers = t.find("tiers");
  if (tiers == t.end() || !tiers->second.is_table() || tiers->second.as_table().empty())
    r.bad("tiers", "missing: a table of tier name = [overrides]");
  for (const auto& [name, v] : tiers->second.as_table()) s.tiers.emplace_back(name, r.strings(v, "tiers." + name));
  std::sort(s.tiers.begin(), s.tiers.end());
  s.default_tier = r.str(t, "", "default_tier", false);
  if (!s.default_tier.empty()) {
    try {
      s.tier(s.default_tier);
    } catch (const std::invalid_argument&) {
      r.bad("default_tier", "'" + s.default_tier + "' is not one of the tiers");
    }
  }
  if (const std::string res = r.str(t, "", "results", false); !res.empty()) s.results = rel(res);
  if (const auto p = t.find("product"); p != t.end()) {
    if (!p->second.is_table()) r.bad("product", "must be a table [product]");
    readProduct(r, p->second.as_table(), s.rows);
  }
  if (const auto rows = t.find("rows"); rows != t.end()) {
    if (!rows->second.is_array()) r.bad("rows", "must be an array of [name, override, ...] arrays");
    for (const auto& row : rows->second.as_array()) {
      auto f = r.strings(row, "rows");
      if (f.empty()) r.bad("rows", "a row needs at least its name");
      s.rows.push_back({f.front(), {f.begin() + 1, f.end()}, {}, {}});
    }
  }
  if (const std::string table = r.str(t, "", "table", false); !table.empty()) readTable(r, rel(table), s.rows);
  if (s.rows.empty()) r.bad("rows", "the sweep has no runs (give [product], rows or table)");
  std::set<std::string> names;
  for (auto& row : s.rows) {
    // scene=NAME picks one of [scenes]; it is not a scene override.
    row.scene_path = s.scene_path;
    row.scene_text = s.scene_text;
    for (auto it = row.overrides.begin(); it != row.overrides.end();) {
      if (it->rfind("scene=", 0) != 0) {
        ++it;
        continue;
      }
      const std::string name = it->substr(6);
      const auto sc = s.scenes.find(name);
      if (sc == s.scenes.end()) r.bad("rows", "run '" + row.name + "' names scene '" + name + "', not one of [scenes]");
      row.scene_path = sc->second.first;
      row.scene_text = sc->second.second;
      it = row.overrides.erase(it);
    }
    checkName(r, "rows", row.name);
    if (!names.insert(row.name).second) r.bad("rows", "run name '" + row.name + "' appears twice");
  }
  if (const auto tr = t.find("tier_rows"); tr != t.end()) {
    if (!tr->second.is_table()) r.bad("tier_rows", "must be a table of tier = [[pattern, override, ...], ...]");
    for (const auto& [tier, v] : tr->second.as_table()) {
      const std::string key = "tier_rows." + tier;
      if (std::none_of(s.tiers.begin(), s.tiers.end(), [&](const auto& x) { return x.first == tier; }))
        r.bad(key, "'" + tier + "' is not one of the tiers");
      if (!v.is_array()) r.bad(key, "must be an array of [pattern, override, ...] arrays");
      for (const auto& e : v.as_array()) {
        auto f = r.strings(e, key);
        if (f.size() < 2) r.bad(key, "an entry needs a row pattern and at least one override");
        if (std::none_of(s.rows.begin(), s.rows.end(),
                         [&](const SweepRow& row) { return fnmatch(f.front().c_str(), row.name.c_str(), 0) == 0; }))
          r.bad(key, "pattern '" + f.front() + "' matches no run");
        s.tier_rows[tier].emplace_back(f.front(), std::vector<std::string>(f.begin() + 1, f.end()));
      }
    }
  }
  if (const auto p = t.find("post"); p != t.end()) {
    if (!p->second.is_table()) r.bad("post", "must be a table [post]");
    const auto& pt = p->second.as_table();
    r.onlyKeys(pt, "post", {"analyse", "plot", "with_failed"});
    if (const auto a = pt.find("with_failed"); a != pt.end()) {
      if (!a->second.is_boolean()) r.bad("post.with_failed", "must be true or false");
      s.post_with_failed = a->second.as_boolean();
    }
    if (const auto a = pt.find("analyse"); a != pt.end()) s.analyse = r.strings(a->second, "post.analyse");
    if (const auto a = pt.find("plot"); a != pt.end()) s.plot = r.strings(a->second, "post.plot");
  }
  return s;
}

bool sameOverrides(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const auto effective = [](const std::vector<std::string>& l) {
    std::map<std::string, std::string> m;
    for (const auto& o : l) {
      const auto eq = o.find('=');
      m[o.substr(0, eq)] = eq == std::string::npos ? "" : o.substr(eq + 1);
    }
    return m;
  };
  return effective(a) == effective(b);
}

void requestSweepStop() { g_sweep_stop = 1; }

namespace {

// --- running --------------------------------------------------------------

struct Entry {
  SweepRow row;                        // name and the full overrides (tier + row)
  std::string dir, state, failure;     // state: finished | failed | interrupted | missing | running | crashed
  std::string action;                  // reused | resume | start | (none)
  double wall_seconds = 0;
  std::vector<std::string> commits;
  pid_t pid = -1;
  int lock = -1;                       // the run's lock while it runs here
  std::chrono::steady_clock::time_point started;
};

pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& log,
            bool append, const std::string& cwd, bool search_path) {
  std::vector<char*> a, e;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  for (const auto& s : env) e.push_back(const_cast<char*>(s.c_str()));
  e.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = -1;
  const int rc = search_path ? posix_spawnp(&pid, a[0], &fa, nullptr, a.data(), e.data())
                             : posix_spawn(&pid, a[0], &fa, nullptr, a.data(), e.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

int waitFor(pid_t pid) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::vector<std::string> environment(bool one_thread) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (!one_thread || std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env.push_back(*e);
  if (one_thread) env.push_back("OMP_NUM_THREADS=1");
  return env;
}

void readBack(Entry& e) {
  e.state = runStatus(e.dir, &e.failure);
  if (e.state == "missing") return;
  const auto f = io::Hdf5File::openReadOnly(e.dir + "/series.h5");
  e.wall_seconds = f.hasAttribute("wall_seconds_total") ? f.numberAttribute("wall_seconds_total")
                   : f.hasAttribute("wall_seconds")     ? f.numberAttribute("wall_seconds")
                                                        : 0;
  e.commits.clear();
  std::stringstream c(f.hasAttribute("git_commits") ? f.stringAttribute("git_commits")
                      : f.hasAttribute("git_commit") ? f.stringAttribute("git_commit")
                                                     : "");
  for (std::string x; std::getline(c, x);)
    if (!x.empty()) e.commits.push_back(x);
}

// Keeps what was there: the old directory goes to OUT/.stale/<name> (an
// older stale copy of the same run is replaced).
void moveAside(const std::string& out, Entry& e, const std::string& why) {
  const fs::path stale = fs::path(out) / ".stale" / e.row.name;
  fs::create_directories(stale.parent_path());
  fs::remove_all(stale);
  fs::rename(e.dir, stale);
  std::fprintf(stderr, "sweep: %s: %s; moved to %s, starting again\n", e.row.name.c_str(), why.c_str(), stale.c_str());
  e.state = "missing";
}

// The one change an interrupted run takes on without starting again: a
// longer bound (run.advection_times, or run.strain), all else the same. It is
// lengthened (run::extendRun) and resumed. Returns the new end, or NaN.
double lengthenedTo(const Entry& e) {
  if (e.state != "interrupted" || !fs::exists(checkpointPath(e.dir)) || !fs::exists(overridesPath(e.dir)) ||
      readText(sceneCopyPath(e.dir)) != e.row.scene_text)
    return NAN;
  try {
    const auto stored = readOverrides(e.dir);
    const auto was = scene::parseScene(e.row.scene_text, e.row.scene_path, stored);
    const auto now = scene::parseScene(e.row.scene_text, e.row.scene_path, e.row.overrides);
    if (was.run_steps > 0 || now.run_steps > 0 || !(now.run_length > was.run_length)) return NAN;
    const std::string key = std::string("run.") + (now.kind == scene::Kind::Shear ? "strain" : "advection_times") + "=";
    const auto without = [&](std::vector<std::string> l) {
      l.erase(std::remove_if(l.begin(), l.end(), [&](const std::string& o) { return o.rfind(key, 0) == 0; }), l.end());
      return l;
    };
    return sameOverrides(without(stored), without(e.row.overrides)) ? now.run_length : NAN;
  } catch (const std::exception&) {
    return NAN;  // stored overrides today's scene code no longer reads: stale
  }
}

// A run's lock, outside its directory (moving a stale directory aside keeps
// it): -1 when another sweep or task holds it. flock works across the nodes of
// a cluster on NFS (Linux emulates it with POSIX locks there).
int lockRun(const std::string& out, const std::string& name) {
  const fs::path dir = fs::path(out) / ".locks";
  fs::create_directories(dir);
  const int fd = ::open((dir / (name + ".lock")).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + (dir / (name + ".lock")).string() + ": " + std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// A lock that a --list only looks at: no folder is created.
bool lockedElsewhere(const std::string& out, const std::string& name) {
  const fs::path file = fs::path(out) / ".locks" / (name + ".lock");
  if (!fs::exists(file)) return false;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_SH | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

void unlock(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// No times of day and no absolute paths: a sweep that changes nothing rewrites the same file.
std::string statusJson(const SweepSpec& spec, const std::string& out, const std::string& tier, const std::vector<Entry>& runs) {
  std::map<std::string, int> counts;
  for (const auto& e : runs) ++counts[e.state];
  std::ostringstream o;
  o << "{\"sweep\": " << io::jsonString(fs::relative(spec.path, out).string()) << ", \"tier\": " << io::jsonString(tier)
    << ", \"total\": " << runs.size() << ", \"counts\": {";
  bool first = true;
  for (const auto& [k, n] : counts) {
    o << (first ? "" : ", ") << io::jsonString(k) << ": " << n;
    first = false;
  }
  o << "},\n \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& e = runs[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << io::jsonString(e.row.name) << ", \"state\": " << io::jsonString(e.state)
      << ", \"failure\": " << io::jsonString(e.failure) << ", \"wall_seconds\": " << io::jsonNumber(e.wall_seconds)
      << ", \"git_commits\": [";
    for (std::size_t k = 0; k < e.commits.size(); ++k) o << (k ? ", " : "") << io::jsonString(e.commits[k]);
    o << "]}";
  }
  o << "]}\n";
  return o.str();
}

std::string minutes(double s) {
  char b[32];
  if (s < 90) std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 5400) std::snprintf(b, sizeof b, "%.0f min", s / 60);
  else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

}  // namespace

int runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  const std::string tier = opt.tier.empty() ? spec.default_tier : opt.tier;
  if (tier.empty()) throw std::invalid_argument("sweep " + spec.path + ": give --tier (the file has no default_tier)");
  const auto& tier_overrides = spec.tier(tier);
  std::string out = opt.out;
  if (out.empty()) {
    if (spec.results.empty()) throw std::invalid_argument("sweep " + spec.path + ": give --out (the file has no 'results')");
    out = (fs::path(spec.results) / tier).string();
  }
  out = fs::absolute(out).lexically_normal().string();
  if (opt.jobs < 1) throw std::invalid_argument("sweep: -j must be >= 1");
  const bool task = !opt.task.empty();
  if (task && (opt.list || !opt.submit.empty() || !opt.only.empty()))
    throw std::invalid_argument("sweep: --task runs one row; it takes no --list, --submit or --only");
  if (task && std::none_of(spec.rows.begin(), spec.rows.end(), [&](const SweepRow& r) { return r.name == opt.task; }))
    throw std::invalid_argument("sweep " + spec.path + ": --task '" + opt.task + "': no such run in the table");
  if (!opt.submit.empty() && opt.submit != "slurm")
    throw std::invalid_argument("sweep: --submit '" + opt.submit + "': the scheduler known is slurm");
  if (!opt.submit.empty()) checkSlurmOptions(opt.slurm);

  // Every row's scene must parse and pass the checks before anything runs.
  std::vector<Entry> runs;
  for (const auto& row : spec.rows) {
    if (task && row.name != opt.task) continue;
    Entry e;
    e.row.name = row.name;
    e.row.scene_path = row.scene_path;
    e.row.scene_text = row.scene_text;
    e.row.overrides = tier_overrides;
    e.row.overrides.insert(e.row.overrides.end(), row.overrides.begin(), row.overrides.end());
    if (const auto tr = spec.tier_rows.find(tier); tr != spec.tier_rows.end())
      for (const auto& [pattern, sets] : tr->second)
        if (fnmatch(pattern.c_str(), row.name.c_str(), 0) == 0) e.row.overrides.insert(e.row.overrides.end(), sets.begin(), sets.end());
    try {
      scene::derive(scene::parseScene(e.row.scene_text, e.row.scene_path, e.row.overrides));
    } catch (const std::exception& x) {
      throw std::invalid_argument("sweep " + spec.path + ": run '" + row.name + "' (tier " + tier + "): " + x.what());
    }
    e.dir = (fs::path(out) / row.name).string();
    runs.push_back(std::move(e));
  }

  // One sweep per output folder: a second one would start the same runs
  // twice. The lock lasts as long as this process (closed at exit).
  if (!opt.list && !task) {
    fs::create_directories(out);
    const int lock = ::open((fs::path(out) / ".sweep.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock < 0 || flock(lock, LOCK_EX | LOCK_NB) != 0)
      throw std::invalid_argument("sweep: another sweep is running in " + out);
  }

  // What each run directory holds, and what to do with it. A run locked
  // elsewhere is being run (or planned) by another sweep or task: not touched.
  for (auto& e : runs) {
    int planning_lock = -1;
    if (opt.list ? lockedElsewhere(out, e.row.name) : (planning_lock = lockRun(out, e.row.name)) < 0) {
      e.state = "running elsewhere";
      continue;
    }
    const bool selected = opt.only.empty() || std::any_of(opt.only.begin(), opt.only.end(), [&](const std::string& p) {
                            return fnmatch(p.c_str(), e.row.name.c_str(), 0) == 0;
                          });
    if (!fs::exists(e.dir)) {
      e.state = "missing";
    } else {
      try {
        readBack(e);
      } catch (const std::exception&) {
        e.state = "unreadable";
      }
      const bool same = readText(sceneCopyPath(e.dir)) == e.row.scene_text && fs::exists(overridesPath(e.dir)) &&
                        sameOverrides(readOverrides(e.dir), e.row.overrides);
      // A row --only leaves out is read, not touched: a stale one stays where
      // it is (reported stale, not finished) until a sweep that selects it.
      const double lengthen = same ? NAN : lengthenedTo(e);
      if (opt.list || !selected) {
        if (!same && e.state != "missing" && std::isnan(lengthen)) e.state = "stale (" + e.state + ")";
      } else if (e.state == "missing" || e.state == "unreadable") {
        moveAside(out, e, e.state == "missing" ? "no series.h5 (the run never started)" : "series.h5 unreadable");
      } else if (!std::isnan(lengthen)) {
        extendRun(e.dir, lengthen);
        std::fprintf(stderr, "sweep: %s: its bound is now %g; lengthened, resuming it from its checkpoint\n",
                     e.row.name.c_str(), lengthen);
      } else if (!same) {
        moveAside(out, e, "its scene or overrides differ from the sweep's");
      } else if (e.state == "interrupted" && !fs::exists(checkpointPath(e.dir))) {
        moveAside(out, e, "interrupted without a checkpoint");
      }
    }
    if (e.state == "finished") e.action = "reused";
    else if (!selected) e.action = "";
    else if (e.state == "interrupted") e.action = "resume";
    else if (e.state == "missing") e.action = "start";
    if (e.state == "finished" && !opt.list) fs::remove(checkpointPath(e.dir));  // kept by a run finished elsewhere
    unlock(planning_lock);
  }
  if (opt.list) {
    for (const auto& e : runs) {
      std::printf("%-24s %-12s", e.row.name.c_str(), e.state.c_str());
      for (const auto& o : e.row.overrides) std::printf(" --set '%s'", o.c_str());
      std::printf("\n");
    }
    return 0;
  }

  fs::create_directories(out);
  const std::string status_path = (fs::path(out) / "sweep_status.json").string();
  const auto writeStatus = [&] {
    if (!task) io::writeTextAtomically(status_path, statusJson(spec, out, tier, runs));
  };

  if (!opt.submit.empty()) {
    SlurmArray job;
    job.job_name = "softpair-" + fs::path(spec.dir).filename().string() + "-" + tier;
    job.executable = fs::canonical(opt.executable).string();
    job.sweep_path = spec.path;
    job.tier = tier;
    job.out = out;
    job.checkpoint_seconds = opt.checkpoint_seconds;
    int elsewhere = 0;
    for (const auto& e : runs) {
      if (e.action == "start" || e.action == "resume") job.names.push_back(e.row.name);
      elsewhere += e.state == "running elsewhere";
    }
    writeStatus();
    if (job.names.empty()) {
      std::fprintf(stderr, "sweep: nothing to submit (%zu runs: every selected run has ended%s)\n", runs.size(),
                   elsewhere ? ", or runs elsewhere" : "");
      return 0;
    }
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", std::gmtime(&now));
    const std::string script_path = (fs::path(out) / "slurm" / (std::string("array-") + stamp + ".sh")).string();
    const std::string id = submitSlurmArray(script_path, slurmArrayScript(job, opt.slurm), opt.slurm);
    std::fprintf(stderr,
                 "sweep: submitted %zu runs as Slurm job array %s (%s; logs %s/slurm/%s_<task>.log)%s\n"
                 "sweep: when it has ended, the same command without SCHEDULER=slurm (or --submit) post-processes\n",
                 job.names.size(), id.c_str(), script_path.c_str(), out.c_str(), id.c_str(),
                 elsewhere ? (", " + std::to_string(elsewhere) + " running elsewhere left out").c_str() : "");
    std::printf("%s\n", id.c_str());
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> walls_here;  // wall times of runs finished by this sweep
  const auto report = [&] {
    int done = 0, failed = 0, running = 0, pending = 0, other = 0, unselected = 0, elsewhere = 0;
    double recorded = 0;
    int n_recorded = 0;
    for (const auto& e : runs) {
      if (e.state == "finished") {
        ++done;
        if (e.wall_seconds > 0) recorded += e.wall_seconds, ++n_recorded;
      } else if (e.state == "failed") ++failed;
      else if (e.state == "running") ++running;
      else if (e.state == "running elsewhere") ++elsewhere;
      else if (e.action == "start" || e.action == "resume") ++pending;
      else if (!opt.only.empty()) ++unselected;
      else ++other;
    }
    // Time left: the mean wall time of runs finished here (else of the
    // finished runs' records), spread over the jobs.
    double mean = 0;
    if (!walls_here.empty()) {
      for (double w : walls_here) mean += w;
      mean /= double(walls_here.size());
    } else if (n_recorded) mean = recorded / n_recorded;
    std::string eta = "unknown";
    if (mean > 0) {
      double left = pending * mean;
      const auto now = std::chrono::steady_clock::now();
      for (const auto& e : runs)
        if (e.state == "running") left += std::max(0.0, mean - std::chrono::duration<double>(now - e.started).count());
      eta = minutes(left / opt.jobs);
    }
    std::fprintf(stderr, "sweep %s/%s: %d done, %d failed, %d running, %d pending of %zu%s; %s elapsed, about %s left\n",
                 fs::path(spec.dir).filename().c_str(), tier.c_str(), done, failed, running, pending, runs.size(),
                 (std::string(other ? ", " + std::to_string(other) + " stopped" : "") +
                  (elsewhere ? ", " + std::to_string(elsewhere) + " running elsewhere" : "") +
                  (unselected ? ", " + std::to_string(unselected) + " not selected (--only)" : "")).c_str(),
                 minutes(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()).c_str(), eta.c_str());
  };
  for (const auto& e : runs)
    if (e.state == "failed") std::fprintf(stderr, "sweep: %s failed earlier (not run again): %s\n", e.row.name.c_str(), e.failure.c_str());
  report();
  writeStatus();

  const auto env = environment(opt.jobs > 1);
  char ckpt[64];
  std::snprintf(ckpt, sizeof ckpt, "%.17g", opt.checkpoint_seconds);
  std::size_t next = 0;
  int running = 0;
  bool forwarded = false, crashed = false;
  auto last_report = std::chrono::steady_clock::now();
  for (;;) {
    while (!g_sweep_stop && running < opt.jobs && next < runs.size()) {
      auto& e = runs[next++];
      if (e.action != "start" && e.action != "resume") continue;
      // Locked again to run it; another sweep or task may have run it since it was planned.
      if ((e.lock = lockRun(out, e.row.name)) < 0) {
        e.state = "running elsewhere";
        e.action.clear();
        std::fprintf(stderr, "sweep: %s is running elsewhere (locked); left alone\n", e.row.name.c_str());
        continue;
      }
      if (fs::exists(e.dir + "/series.h5")) {
        try {
          readBack(e);
        } catch (const std::exception&) {
        }
        if (e.state == "finished" || e.state == "failed") {
          std::fprintf(stderr, "sweep: %s has %s elsewhere\n", e.row.name.c_str(), e.state.c_str());
          e.action = e.state == "finished" ? "reused" : "";
          unlock(e.lock);
          continue;
        }
        if (e.state == "interrupted" && fs::exists(checkpointPath(e.dir))) e.action = "resume";
      }
      std::vector<std::string> argv = {opt.executable, "run"};
      if (e.action == "resume") argv.insert(argv.end(), {"--resume", e.dir});
      else {
        argv.insert(argv.end(), {e.row.scene_path, "--out", e.dir, "--no-csv"});
        for (const auto& o : e.row.overrides) argv.insert(argv.end(), {"--set", o});
      }
      argv.insert(argv.end(), {"--checkpoint-seconds", ckpt});
      fs::create_directories(e.dir);
      e.pid = spawn(argv, env, e.dir + "/log.txt", e.action == "resume", "", false);
      e.state = "running";
      e.started = std::chrono::steady_clock::now();
      ++running;
      std::fprintf(stderr, "sweep: %s %s\n", e.action == "resume" ? "resuming" : "starting", e.row.name.c_str());
    }
    if (running == 0) break;
    if (g_sweep_stop && !forwarded) {  // the runs checkpoint and exit 4
      for (const auto& e : runs)
        if (e.state == "running") kill(e.pid, SIGTERM);
      forwarded = true;
    }
    int st = 0;
    const pid_t pid = waitpid(-1, &st, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (std::chrono::steady_clock::now() - last_report > std::chrono::minutes(10)) {  // long runs: a sign of life
        report();
        last_report = std::chrono::steady_clock::now();
      }
      continue;
    }
    auto it = std::find_if(runs.begin(), runs.end(), [&](const Entry& e) { return e.pid == pid && e.state == "running"; });
    if (it == runs.end()) continue;
    --running;
    Entry& e = *it;
    unlock(e.lock);
    const int rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    try {
      readBack(e);
    } catch (const std::exception& x) {
      e.state = "crashed";
      e.failure = x.what();
    }
    if (rc == 0 && e.state == "finished") {
      fs::remove(checkpointPath(e.dir));  // tens of MB; a finished run is never resumed
      walls_here.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - e.started).count());
      std::fprintf(stderr, "sweep: %s finished (%s)\n", e.row.name.c_str(), minutes(e.wall_seconds).c_str());
    } else if (rc == 3) {
      std::fprintf(stderr, "sweep: %s FAILED: %s\n", e.row.name.c_str(), e.failure.c_str());
    } else if (rc == 4) {
      std::fprintf(stderr, "sweep: %s interrupted (checkpoint written; the next sweep resumes it)\n", e.row.name.c_str());
    } else {
      if (e.state != "crashed" && e.state != "interrupted") e.state = "crashed";
      crashed = true;
      std::fprintf(stderr, "sweep: %s stopped with exit status %d (see %s/log.txt)\n", e.row.name.c_str(), rc, e.dir.c_str());
    }
    e.action.clear();
    report();
    last_report = std::chrono::steady_clock::now();
    writeStatus();
  }
  writeStatus();
  const bool all_finished = std::all_of(runs.begin(), runs.end(), [&](const Entry& e) {
    return e.state == "finished" || (spec.post_with_failed && e.state == "failed");
  });
  if (g_sweep_stop) {
    std::fprintf(stderr, "sweep: interrupted; run the same command again to go on\n");
    return 4;
  }
  if (task) {  // one row: its own exit status, no post-processing
    const Entry& e = runs.front();
    if (e.state == "finished" || e.state == "running elsewhere") return 0;
    if (e.state == "failed") return 3;
    return crashed ? 1 : 4;
  }
  if (!all_finished) {
    const bool failed = std::any_of(runs.begin(), runs.end(), [](const Entry& e) { return e.state == "failed"; });
    std::fprintf(stderr, "sweep: not every run finished (%s); post-processing skipped (%s)\n",
                 failed && !spec.post_with_failed ? "failures are kept, not re-run" : "see above", status_path.c_str());
    if (crashed) return 1;
    if (failed && !spec.post_with_failed) return 3;
    // --only: the selected rows are done; the others were never asked for.
    const bool selected_done = !opt.only.empty() && std::none_of(runs.begin(), runs.end(), [](const Entry& e) {
      return e.state == "running" || e.state == "interrupted" || e.state == "crashed";
    });
    return selected_done ? 0 : 4;
  }
  if (!opt.post) return 0;
  const std::map<std::string, std::string> vars = {{"dir", spec.dir}, {"out", out}, {"tier", tier}};
  if (!spec.analyse.empty()) {
    std::vector<std::string> argv = {opt.executable, "analyse"};
    for (const auto& a : spec.analyse) argv.push_back(substitute(a, vars));
    argv.insert(argv.end(), {"--out", out});
    for (const auto& e : runs) argv.push_back(e.dir);
    if (const int rc = waitFor(spawn(argv, environment(false), "", false, "", false)); rc != 0) {
      std::fprintf(stderr, "sweep: analyse exited with status %d\n", rc);
      return 1;
    }
  }
  if (!spec.plot.empty()) {
    std::vector<std::string> argv;
    for (const auto& a : spec.plot) argv.push_back(substitute(a, vars));
    if (const int rc = waitFor(spawn(argv, environment(false), "", false, out, true)); rc != 0) {
      std::fprintf(stderr, "sweep: %s exited with status %d\n", argv[0].c_str(), rc);
      return 1;
    }
  }
  return 0;
}

}  // namespace softpair::run
