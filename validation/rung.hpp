#pragma once
// A rung of the validation ladder reports a list of cases; each compares one
// measured error against its tolerance, which is stated with its reference.
#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

namespace softpair::validation {

struct Case {
  std::string name;
  double error;      // measured (relative unless the name says otherwise)
  double tolerance;  // pass if error <= tolerance
  std::string reference;  // what the error is measured against, and at which resolution
  std::string detail;     // further measured numbers (free text)
  bool pass() const { return error <= tolerance; }  // NaN fails
};

struct Report {
  std::string rung;
  bool quick = false;
  std::vector<Case> cases;
  double wall_seconds = 0;
  bool allPass() const;
  std::string toJson() const;
  std::string toText() const;
};

// Runs a rung by name ("fluid", "membrane", "capsule-shear", "shear-pair", "duct-migration"); throws std::invalid_argument for unknown rungs.
Report runRung(const std::string& rung, bool quick);
std::vector<std::string> rungNames();

// printf-style formatting of the numbers in a case's detail text (checked by -Wformat).
__attribute__((format(printf, 1, 2))) inline std::string fmt(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

Report runFluidRung(bool quick);
Report runCapsuleShearRung(bool quick);
Report runMembraneRung(bool quick);
Report runShearPairRung(bool quick);
Report runDuctMigrationRung(bool quick);

}  // namespace softpair::validation
