#pragma once
// Build provenance written into every output (git commit, compiler, flags).
#include <string>

namespace softpair::run {
std::string gitCommit();
std::string buildDescription();  // compiler, -march, build type
int maxThreads();                // OpenMP threads this process would use
}  // namespace softpair::run
