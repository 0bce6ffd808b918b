#include "io/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace softpair::io {

std::string readFileBytes(const std::string& path) {
  std::string b;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read " + path);
  std::error_code ec;
  if (const auto n = std::filesystem::file_size(path, ec); !ec) b.reserve(n);
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) b.append(buf, n);
  const bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) throw std::runtime_error("cannot read " + path);
  return b;
}

void writeFileAtomically(const std::string& path, const std::string& b) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + tmp);
  std::size_t done = 0;
  while (done < b.size()) {
    const ssize_t w = ::write(fd, b.data() + done, b.size() - done);
    if (w <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + tmp);
    }
    done += std::size_t(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) throw std::runtime_error("cannot sync " + tmp);
  std::filesystem::rename(tmp, path);  // atomic on POSIX
}

}  // namespace softpair::io
