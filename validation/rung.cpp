#include "rung.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/json.hpp"
#include "run/version.hpp"

namespace softpair::validation {

bool Report::allPass() const {
  for (const auto& c : cases)
    if (!c.pass()) return false;
  return !cases.empty();
}

using io::jsonNumber;
using io::jsonString;

std::string Report::toJson() const {
  std::ostringstream o;
  o << "{\"rung\": " << jsonString(rung) << ", \"quick\": " << (quick ? "true" : "false")
    << ", \"pass\": " << (allPass() ? "true" : "false") << ", \"wall_seconds\": " << jsonNumber(wall_seconds)
    << ", \"threads\": " << run::maxThreads() << ", \"git_commit\": " << jsonString(run::gitCommit())
    << ", \"cases\": [";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << jsonString(c.name) << ", \"error\": " << jsonNumber(c.error)
      << ", \"tolerance\": " << jsonNumber(c.tolerance) << ", \"pass\": " << (c.pass() ? "true" : "false")
      << ", \"reference\": " << jsonString(c.reference) << ", \"detail\": " << jsonString(c.detail) << "}";
  }
  o << "]}";
  return o.str();
}

std::string Report::toText() const {
  std::ostringstream o;
  int passed = 0, failed = 0;
  for (const auto& c : cases) {
    char b[256];
    std::snprintf(b, sizeof b, "%-4s %-52s error %.3e  tol %.3e\n", c.pass() ? "ok" : "FAIL", c.name.c_str(), c.error,
                  c.tolerance);
    o << b;
    (c.pass() ? passed : failed)++;
  }
  o << "rung " << rung << (quick ? " (quick)" : "") << ": " << passed << " passed, " << failed << " failed\n";
  return o.str();
}

std::vector<std::string> rungNames() { return {"fluid", "membrane", "capsule-shear", "shear-pair", "duct-migration"}; }

Report runRung(const std::string& rung, bool quick) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  if (rung == "fluid") r = runFluidRung(quick);
  else if (rung == "membrane") r = runMembraneRung(quick);
  else if (rung == "capsule-shear") r = runCapsuleShearRung(quick);
  else if (rung == "shear-pair") r = runShearPairRung(quick);
  else if (rung == "duct-migration") r = runDuctMigrationRung(quick);
  else {
    std::string known;
    for (const auto& n : rungNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown validation rung '" + rung + "' (known: " + known + ")");
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace softpair::validation
