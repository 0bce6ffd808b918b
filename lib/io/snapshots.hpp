#pragma once
// Field snapshots for ParaView: OUT/fields.h5 holds, per snapshot, the
// density and velocity on the lattice (float32, [z][y][x] and [z][y][x][3])
// and each capsule's vertex positions; the triangle lists are stored once.
// OUT/fields.xmf (XDMF 2) describes them as a temporal collection: a uniform
// grid with node-centred density and velocity, and one triangle surface per
// capsule. It is rewritten atomically after every snapshot.
#include <array>
#include <string>
#include <vector>

#include "io/hdf5_series.hpp"
#include "lattice/fluid.hpp"
#include "membrane/mesh.hpp"

namespace softpair::io {

class SnapshotWriter {
 public:
  // Creates fields.h5 in `dir` (or reopens it when resuming) and writes the faces.
  SnapshotWriter(const std::string& dir, const std::array<long, 3>& nodes,
                 const std::vector<std::vector<membrane::Face>>& capsule_faces, bool resume);
  // One snapshot at lattice step `step` (scene time `time`); replaces an
  // existing snapshot of the same step (a resumed run rewrites it identically).
  void write(long step, double time, const lattice::Fluid& fluid,
             const std::vector<std::vector<membrane::Vec3>>& capsule_vertices);
  int count() const { return int(steps_.size()); }
  // Drops snapshots after `step` from the list (a resumed run rewrites them).
  void forgetAfter(long step);

 private:
  void writeXdmf() const;
  std::string dir_;
  std::array<long, 3> nodes_;
  std::vector<int> vertices_, faces_;
  Hdf5File file_;
  std::vector<long> steps_;
  std::vector<double> times_;
};

}  // namespace softpair::io
