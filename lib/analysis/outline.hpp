#pragma once
// The outline of a closed triangulated surface in a plane (paper Fig. 6: the
// capsules' outlines in the duct's mid-plane): the segments where the plane
// cuts its triangles. Pure geometry on vertex positions.
#include <array>
#include <vector>

namespace softpair::analysis {

struct Segment2 {
  std::array<double, 2> a, b;  // the two in-plane coordinates (for axis 1: x, z)
};

// The plane coord[axis] = value cuts each triangle with vertices on both
// sides in one segment (a vertex exactly on the plane counts as above it, so
// no segment is reported twice). Throws std::invalid_argument for axis
// outside 0-2 or a face index outside the vertices.
std::vector<Segment2> planeSection(const std::vector<std::array<double, 3>>& x,
                                   const std::vector<std::array<int, 3>>& faces, int axis, double value);

}  // namespace softpair::analysis
