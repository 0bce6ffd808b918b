#include "coupling/kernels.hpp"

#include <stdexcept>

namespace softpair::coupling {

Kernel parseKernel(const std::string& s) {
  if (s == "2pt") return Kernel::TwoPoint;
  if (s == "3pt") return Kernel::ThreePoint;
  if (s == "4pt") return Kernel::FourPoint;
  throw std::invalid_argument("IB kernel '" + s + "' is not one of 2pt, 3pt, 4pt");
}

const char* name(Kernel k) {
  return k == Kernel::TwoPoint ? "2pt" : k == Kernel::ThreePoint ? "3pt" : "4pt";
}

}  // namespace softpair::coupling
