#pragma once
// Whole-file reads and atomic replacement, for the run directory's small
// files (checkpoints, the copy of series.h5 they carry, fields.xmf).
#include <string>

namespace softpair::io {

// The bytes of a file (throws std::runtime_error naming it when unreadable).
std::string readFileBytes(const std::string& path);
// Replaces `path` by `bytes` atomically (temporary file, fsync, rename): a
// kill at any moment leaves the old file or the new one.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace softpair::io
