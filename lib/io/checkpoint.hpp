#pragma once
// Checkpoints: the fluid state, the capsule vertex positions, how far the
// outputs had got and copies of the run's small output files (series.h5), in
// one binary file with a checksum. Written atomically (temporary file, fsync,
// rename), so a run killed at any moment leaves the previous checkpoint
// intact. HDF5 files are not crash-safe: a SIGKILL inside an HDF5 write can
// leave series.h5 unreadable (seen about once in 30 kills at a checkpoint per
// output), so a resume restores the copy, which matches the state exactly.
// A checkpoint of another scene, a truncated file or a checksum mismatch is
// refused with a message naming the problem. Format 1 (no copies) still reads.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/files.hpp"  // readFileBytes, writeFileAtomically (callers of the checkpoint use both)
#include "lattice/fluid.hpp"
#include "membrane/mesh.hpp"

namespace softpair::io {

struct CheckpointInfo {
  std::uint64_t scene_hash = 0;        // of the scene text and overrides
  std::vector<std::int64_t> series_rows;  // rows per capsule series at the checkpoint
  std::vector<std::int64_t> csv_bytes;    // bytes per capsule CSV at the checkpoint
  // Output files as they were at the checkpoint: name (within the run
  // directory) and bytes. Empty in format-1 checkpoints.
  std::vector<std::pair<std::string, std::string>> files;
};

std::uint64_t fnv1a(const std::string& data, std::uint64_t seed = 1469598103934665603ull);
std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t seed = 1469598103934665603ull);

void writeCheckpoint(const std::string& path, const CheckpointInfo& info, const lattice::Fluid& fluid,
                     const std::vector<std::vector<membrane::Vec3>>& positions);

// Restores into `fluid` and `positions` (whose sizes must match); returns the
// stored info. Throws std::runtime_error naming the file and the problem.
CheckpointInfo readCheckpoint(const std::string& path, std::uint64_t expected_scene_hash, lattice::Fluid& fluid,
                              std::vector<std::vector<membrane::Vec3>>& positions);

// Re-keys the checkpoint at `path` from scene hash `from` to `to` (a run whose
// bound was lengthened: run::extendRun), keeping its state byte for byte and
// renewing the checksum; refused, naming the reason, if it is not a valid
// checkpoint of `from`. Written atomically.
void rekeyCheckpoint(const std::string& path, std::uint64_t from, std::uint64_t to);

}  // namespace softpair::io
