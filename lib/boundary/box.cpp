#include "boundary/box.hpp"

#include <cmath>
#include <stdexcept>

namespace softpair::boundary {

const char* axisName(int axis) {
  static const char* names[3] = {"x", "y", "z"};
  return names[axis];
}

void Box::validate() const {
  for (int a = 0; a < 3; ++a) {
    if (nodes[a] <= 0)
      throw std::invalid_argument(std::string("box size along ") + axisName(a) + " is " +
                                  std::to_string(nodes[a]) + ": a box needs at least one fluid node per axis");
    if (nodes[a] > 1 << 20)
      throw std::invalid_argument(std::string("box size along ") + axisName(a) + " is " +
                                  std::to_string(nodes[a]) + ", above the limit of 2^20");
    if (axes[a].kind != AxisKind::Walls) continue;
    for (const auto* u : {&axes[a].low_wall_velocity, &axes[a].high_wall_velocity}) {
      for (double v : *u)
        if (!std::isfinite(v)) throw std::invalid_argument(std::string("wall velocity on axis ") + axisName(a) + " is not finite");
      if ((*u)[a] != 0.0)
        throw std::invalid_argument(std::string("wall velocity normal to the ") + axisName(a) +
                                    " walls must be zero (walls move in their own plane)");
    }
  }
  // Node indices are 32-bit in the boundary link lists.
  double padded = double(nodes[0] + 2) * double(nodes[1] + 2) * double(nodes[2] + 2);
  if (padded >= 4.0e9) throw std::invalid_argument("box has too many nodes (padded size >= 4e9)");
}

Box periodicBox(long nx, long ny, long nz) {
  Box b;
  b.nodes = {nx, ny, nz};
  return b;
}

Box ductBox(long nx, long ny, long nz) {
  Box b = periodicBox(nx, ny, nz);
  b.axes[1].kind = AxisKind::Walls;
  b.axes[2].kind = AxisKind::Walls;
  return b;
}

}  // namespace softpair::boundary
