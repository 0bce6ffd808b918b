#include "io/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <istream>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <stdexcept>

#include "io/files.hpp"

namespace softpair::io {

namespace {
constexpr char kMagic[16] = "SOFTPAIR-CKPT-2";
constexpr char kMagicV1[16] = "SOFTPAIR-CKPT-1";  // before the file copies (session 16)

template <class T>
void put(std::string& b, const T& v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T get(const std::string& b, std::size_t& at, const std::string& path) {
  if (at + sizeof(T) > b.size()) throw std::runtime_error("checkpoint " + path + " is truncated");
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  at += sizeof v;
  return v;
}
// std::ostringstream grows by copying (about 1.5 s per 100 MB here, most of a
// checkpoint's cost): the fluid state is appended straight into the reserved
// buffer, and read back from a view of the file's bytes.
struct AppendBuf : std::streambuf {
  explicit AppendBuf(std::string& s) : s_(s) {}
  std::streamsize xsputn(const char* p, std::streamsize n) override {
    s_.append(p, std::size_t(n));
    return n;
  }
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof())) s_.push_back(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::string& s_;
};
struct ViewBuf : std::streambuf {
  ViewBuf(const char* begin, const char* end) {
    char* b = const_cast<char*>(begin);  // read-only use: the get area is never written
    setg(b, b, const_cast<char*>(end));
  }
};
}  // namespace

std::uint64_t fnv1a(const std::string& data, std::uint64_t h) { return fnv1a(data.data(), data.size(), h); }

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h) {
  for (const unsigned char ch : std::string_view(data, n)) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

// A checkpoint's bytes, its magic (either version) and checksum verified;
// refused naming the file otherwise.
static std::string checkedBytes(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("no checkpoint " + path);
  std::string b = readFileBytes(path);
  const bool v1 = b.size() >= sizeof kMagic && std::memcmp(b.data(), kMagicV1, sizeof kMagic) == 0;
  if (b.size() < sizeof kMagic + 16 || (!v1 && std::memcmp(b.data(), kMagic, sizeof kMagic) != 0))
    throw std::runtime_error("checkpoint " + path + " is not a SoftPair checkpoint (bad magic)");
  std::uint64_t stored;
  std::memcpy(&stored, b.data() + b.size() - 8, 8);
  if (fnv1a(b.data(), b.size() - 8) != stored)
    throw std::runtime_error("checkpoint " + path + " is corrupt (checksum mismatch)");
  return b;
}

void writeCheckpoint(const std::string& path, const CheckpointInfo& info, const lattice::Fluid& fluid,
                     const std::vector<std::vector<membrane::Vec3>>& positions) {
  std::string b;
  std::size_t vertices = 0;
  for (const auto& p : positions) vertices += p.size();
  std::size_t copies = 0;
  for (const auto& f : info.files) copies += 16 + f.first.size() + f.second.size();
  b.reserve(sizeof kMagic + 64 + positions.size() * 24 + vertices * 24 + copies + fluid.stateBytes() + 64);
  b.append(kMagic, sizeof kMagic);
  put(b, info.scene_hash);
  put(b, std::uint64_t(positions.size()));
  for (std::size_t c = 0; c < positions.size(); ++c) {
    put(b, std::uint64_t(positions[c].size()));
    put(b, std::int64_t(c < info.series_rows.size() ? info.series_rows[c] : 0));
    put(b, std::int64_t(c < info.csv_bytes.size() ? info.csv_bytes[c] : 0));
    for (const auto& x : positions[c]) b.append(reinterpret_cast<const char*>(x.data()), 3 * sizeof(double));
  }
  put(b, std::uint64_t(info.files.size()));
  for (const auto& [name, bytes] : info.files) {
    put(b, std::uint64_t(name.size()));
    b.append(name);
    put(b, std::uint64_t(bytes.size()));
    b.append(bytes);
  }
  put(b, std::uint64_t(fluid.stateBytes()));
  {
    AppendBuf buf(b);
    std::ostream fs(&buf);
    fluid.writeState(fs);
  }
  put(b, fnv1a(b));
  writeFileAtomically(path, b);  // the old checkpoint stays until the rename
}

void rekeyCheckpoint(const std::string& path, std::uint64_t from, std::uint64_t to) {
  std::string b = checkedBytes(path);
  std::uint64_t sum, hash;
  std::memcpy(&hash, b.data() + sizeof kMagic, 8);
  if (hash != from)
    throw std::runtime_error("checkpoint " + path + " belongs to a different scene (or different --set overrides)");
  std::memcpy(b.data() + sizeof kMagic, &to, 8);
  sum = fnv1a(b.data(), b.size() - 8);
  std::memcpy(b.data() + b.size() - 8, &sum, 8);
  writeFileAtomically(path, b);
}

CheckpointInfo readCheckpoint(const std::string& path, std::uint64_t expected_scene_hash, lattice::Fluid& fluid,
                              std::vector<std::vector<membrane::Vec3>>& positions) {
  const std::string b = checkedBytes(path);
  const bool v1 = std::memcmp(b.data(), kMagicV1, sizeof kMagic) == 0;
  std::size_t at = sizeof kMagic;
  CheckpointInfo info;
  info.scene_hash = get<std::uint64_t>(b, at, path);
  if (info.scene_hash != expected_scene_hash)
    throw std::runtime_error("checkpoint " + path + " belongs to a different scene (or different --set overrides)");
  const auto ncaps = get<std::uint64_t>(b, at, path);
  if (ncaps != positions.size())
    throw std::runtime_error("checkpoint " + path + " has " + std::to_string(ncaps) + " capsules, the scene " +
                             std::to_string(positions.size()));
  for (auto& p : positions) {
    const auto nv = get<std::uint64_t>(b, at, path);
    if (nv != p.size()) throw std::runtime_error("checkpoint " + path + ": capsule mesh size does not match the scene");
    info.series_rows.push_back(get<std::int64_t>(b, at, path));
    info.csv_bytes.push_back(get<std::int64_t>(b, at, path));
    for (auto& x : p)
      for (int d = 0; d < 3; ++d) x[d] = get<double>(b, at, path);
  }
  const auto nfiles = v1 ? 0 : get<std::uint64_t>(b, at, path);
  const auto take = [&](std::uint64_t n) {
    if (at + n > b.size()) throw std::runtime_error("checkpoint " + path + " is truncated");
    std::string s = b.substr(at, n);
    at += n;
    return s;
  };
  for (std::uint64_t k = 0; k < nfiles; ++k) {
    std::string name = take(get<std::uint64_t>(b, at, path));
    info.files.emplace_back(std::move(name), take(get<std::uint64_t>(b, at, path)));
  }
  const auto state = get<std::uint64_t>(b, at, path);
  if (state != fluid.stateBytes())
    throw std::runtime_error("checkpoint " + path + ": fluid state size does not match the scene (box or precision)");
  ViewBuf buf(b.data() + at, b.data() + b.size() - 8);
  std::istream in(&buf);
  fluid.readState(in);
  return info;
}

}  // namespace softpair::io
