// Checkpoints (lib/io/checkpoint.hpp): the state, the output rows and the
// copies of the run's output files come back as written; format-1 files (no
// copies, before session 16) still read; damage is refused by name.
#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

using namespace softpair;

namespace {

std::unique_ptr<lattice::Fluid> fluid(double rho0) {
  lattice::FluidParams fp;
  auto f = lattice::Fluid::create(boundary::periodicBox(6, 5, 4), fp);
  f->initialise([&](long x, long y, long z, double& rho, lattice::Vec3& u) {
    rho = rho0 + 1e-3 * double(x + 7 * y + 31 * z);
    u = {0.01 * x, -0.02 * y, 0.003 * z};
  });
  return f;
}

struct Dir {
  Dir() : path(std::filesystem::temp_directory_path() / ("softpair_ckpt_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(path);
  }
  ~Dir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

io::CheckpointInfo info() {
  io::CheckpointInfo i;
  i.scene_hash = 0x1234;
  i.series_rows = {17, 17};
  i.csv_bytes = {900, 901};
  std::string binary("\0\x01series\xff", 9);
  i.files = {{"series.h5", binary + std::string(5000, 'x')}, {"other.h5", ""}};
  return i;
}

std::vector<std::vector<membrane::Vec3>> positions() {
  return {{membrane::Vec3(1, 2, 3), membrane::Vec3(-1, 0.5, 1e-9)}, {membrane::Vec3(4, 5, 6)}};
}

}  // namespace

TEST(Checkpoint, RoundTripsStateRowsAndFileCopies) {
  const Dir d;
  const auto src = fluid(1.0);
  io::writeCheckpoint(d.file("c.bin"), info(), *src, positions());
  auto dst = fluid(2.0);
  std::vector<std::vector<membrane::Vec3>> x = {{membrane::Vec3(0, 0, 0), membrane::Vec3(0, 0, 0)}, {membrane::Vec3(0, 0, 0)}};
  const auto back = io::readCheckpoint(d.file("c.bin"), 0x1234, *dst, x);
  EXPECT_EQ(back.series_rows, info().series_rows);
  EXPECT_EQ(back.csv_bytes, info().csv_bytes);
  EXPECT_EQ(back.files, info().files);
  EXPECT_EQ(x, positions());
  for (long z = 0; z < 4; ++z)
    for (long y = 0; y < 5; ++y)
      for (long x0 = 0; x0 < 6; ++x0) EXPECT_EQ(dst->density(x0, y, z), src->density(x0, y, z));
}

// A format-1 checkpoint is a format-2 one without the file-copy block: built
// here from a format-2 file with no copies, it reads with no copies.
TEST(Checkpoint, ReadsFormatOneWithoutCopies) {
  const Dir d;
  auto i = info();
  i.files.clear();
  const auto src = fluid(1.0);
  io::writeCheckpoint(d.file("c2.bin"), i, *src, positions());
  std::string b = io::readFileBytes(d.file("c2.bin"));
  std::memcpy(b.data(), "SOFTPAIR-CKPT-1", 16);
  // The copies block (a count of zero) sits after the capsules: magic, hash,
  // count, then per capsule its size, rows, bytes and vertices.
  std::size_t at = 16 + 8 + 8;
  for (const auto& p : positions()) at += 24 + 24 * p.size();
  std::uint64_t n = 1;
  std::memcpy(&n, b.data() + at, 8);
  ASSERT_EQ(n, 0u);
  b.erase(at, 8);
  b.resize(b.size() - 8);
  const std::uint64_t sum = io::fnv1a(b);
  b.append(reinterpret_cast<const char*>(&sum), 8);
  io::writeFileAtomically(d.file("c1.bin"), b);
  auto dst = fluid(2.0);
  auto x = positions();
  const auto back = io::readCheckpoint(d.file("c1.bin"), 0x1234, *dst, x);
  EXPECT_TRUE(back.files.empty());
  EXPECT_EQ(back.series_rows, i.series_rows);
  EXPECT_EQ(dst->density(3, 2, 1), src->density(3, 2, 1));
}

TEST(Checkpoint, RefusesDamageAndOtherScenesByName) {
  const Dir d;
  const auto src = fluid(1.0);
  io::writeCheckpoint(d.file("c.bin"), info(), *src, positions());
  auto x = positions();
  const auto message = [&](const std::string& path, std::uint64_t hash) {
    try {
      auto dst = fluid(1.0);
      io::readCheckpoint(path, hash, *dst, x);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message(d.file("c.bin"), 99).find("different scene"), std::string::npos);
  std::string b = io::readFileBytes(d.file("c.bin"));
  b[100] ^= 0x55;  // inside the copy of series.h5
  io::writeFileAtomically(d.file("flipped.bin"), b);
  EXPECT_NE(message(d.file("flipped.bin"), 0x1234).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(message(d.file("absent.bin"), 0x1234).find("no checkpoint"), std::string::npos);
  io::writeFileAtomically(d.file("short.bin"), "SOFTPAIR");
  EXPECT_NE(message(d.file("short.bin"), 0x1234).find("bad magic"), std::string::npos);
}
