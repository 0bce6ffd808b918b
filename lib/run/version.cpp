#include "run/version.hpp"

#include <omp.h>

#include "git_commit.hpp"  // generated at build time (cmake/git_commit.cmake)

namespace softpair::run {

std::string gitCommit() { return SOFTPAIR_GIT_COMMIT; }

std::string buildDescription() {
  std::string s = "gcc " __VERSION__;
#ifdef __AVX512F__
  s += ", avx512";
#elif defined(__AVX2__)
  s += ", avx2";
#endif
#ifdef NDEBUG
  s += ", release";
#endif
  return s;
}

int maxThreads() { return omp_get_max_threads(); }

}  // namespace softpair::run
