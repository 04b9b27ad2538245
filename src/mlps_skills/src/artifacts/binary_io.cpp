#include "artifacts/binary_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <random>
#include <sstream>

namespace mlps_skills {
namespace binio {

uint64_t fnv1a64(const void* data, size_t n, uint64_t h) {
  // Eight independent FNV lanes folded at the end: the byte-serial chain costs ~1 ns/byte on
  // multi-megabyte weight files. Every step is a bijection of the lane state, so any change
  // confined to one lane (e.g. any single corrupted byte) always changes the result.
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t lanes[8];
  for (int k = 0; k < 8; ++k) lanes[k] = h ^ (0x9E3779B97F4A7C15ULL * (k + 1));
  size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (int k = 0; k < 8; ++k) lanes[k] = (lanes[k] ^ p[i + k]) * 1099511628211ULL;
  for (; i < n; ++i) lanes[0] = (lanes[0] ^ p[i]) * 1099511628211ULL;
  uint64_t out = h;
  for (int k = 0; k < 8; ++k) {
    for (int b = 0; b < 8; ++b) out = (out ^ ((lanes[k] >> (8 * b)) & 0xFF)) * 1099511628211ULL;
  }
  return out ^ static_cast<uint64_t>(n);
}

void atomicWriteFile(const std::string& path, const std::string& bytes) {
  std::random_device rd;
  std::stringstream tmp_name;
  tmp_name << path << ".tmp-" << ::getpid() << "-" << std::hex << rd();
  const std::string tmp = tmp_name.str();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create '" + tmp + "': " + std::strerror(errno));
  size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + off, bytes.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(err));
    }
    off += static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot flush '" + tmp + "': " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path +
                             "': " + std::strerror(err));
  }
}

std::string seal(const char (&magic)[9], uint32_t version, const std::string& payload) {
  Writer w;
  w.putArray(magic, 8);
  w.put<uint32_t>(version);
  w.put<uint64_t>(8 + 4 + 8 + payload.size() + 8);
  w.bytes() += payload;
  const uint64_t sum = fnv1a64(w.bytes().data(), w.bytes().size());
  w.put<uint64_t>(sum);
  return std::move(w.bytes());
}

std::string unseal(const std::string& bytes, const char (&magic)[9], uint32_t version,
                   const std::string& what) {
  constexpr size_t kOverhead = 8 + 4 + 8 + 8;
  if (bytes.size() < kOverhead)
    throw std::runtime_error(what + ": truncated (" + std::to_string(bytes.size()) +
                             " bytes, the header alone needs " + std::to_string(kOverhead) + ")");
  if (std::memcmp(bytes.data(), magic, 8) != 0)
    throw std::runtime_error(what + ": bad magic (expected \"" + std::string(magic) + "\")");
  uint32_t v;
  uint64_t total, stored;
  std::memcpy(&v, bytes.data() + 8, 4);
  std::memcpy(&total, bytes.data() + 12, 8);
  if (v != version)
    throw std::runtime_error(what + ": version " + std::to_string(v) +
                             " is not supported (this build reads version " +
                             std::to_string(version) + ")");
  if (total > bytes.size())
    throw std::runtime_error(what + ": truncated (" + std::to_string(bytes.size()) + " of " +
                             std::to_string(total) + " bytes)");
  if (total < bytes.size())
    throw std::runtime_error(what + ": " + std::to_string(bytes.size() - total) +
                             " trailing bytes after its recorded size " + std::to_string(total));
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a64(bytes.data(), bytes.size() - 8) != stored)
    throw std::runtime_error(what + ": checksum mismatch (the file is corrupt)");
  return bytes.substr(20, bytes.size() - kOverhead);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + path + "'");
  return ss.str();
}

}  // namespace binio
}  // namespace mlps_skills
