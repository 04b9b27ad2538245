// Private helpers for the project's binary files (weights, replay, checkpoints): little-endian
// POD writing/reading with bounds checks, a 64-bit FNV-1a checksum and atomic file replacement.
// Not installed: include/mlps_skills/ exposes only the formats' owners (WeightFile,
// MultiTaskReplay).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mlps_skills {
namespace binio {

uint64_t fnv1a64(const void* data, size_t n, uint64_t h = 1469598103934665603ULL);

// Writes `bytes` to `path` through a temporary file in the same directory, fsync and rename, so
// readers see either the old file or the complete new one. Throws std::runtime_error on failure
// (the temporary file is removed).
void atomicWriteFile(const std::string& path, const std::string& bytes);

// Whole file into memory; throws std::runtime_error naming the path if it cannot be read.
std::string readFile(const std::string& path);

// Self-checking container: magic (8 bytes), u32 version, u64 total size, payload, u64 checksum of
// everything before it. unseal() throws std::runtime_error("<what>: ...") naming a bad magic,
// unsupported version, truncation, trailing bytes or a checksum mismatch, and returns the payload.
std::string seal(const char (&magic)[9], uint32_t version, const std::string& payload);
std::string unseal(const std::string& bytes, const char (&magic)[9], uint32_t version,
                   const std::string& what);

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "POD only");
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void putArray(const T* p, size_t n) {
    static_assert(std::is_trivially_copyable<T>::value, "POD only");
    buf_.append(reinterpret_cast<const char*>(p), n * sizeof(T));
  }
  void putString(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size()));
    buf_.append(s);
  }
  std::string& bytes() { return buf_; }

 private:
  std::string buf_;
};

// Reads from [data, data+size); every read checks the remaining length and throws
// std::runtime_error("<what>: truncated while reading <field>") otherwise.
class Reader {
 public:
  Reader(const char* data, size_t size, std::string what)
      : p_(data), n_(size), what_(std::move(what)) {}
  template <class T>
  T get(const char* field) {
    static_assert(std::is_trivially_copyable<T>::value, "POD only");
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, p_ + off_, sizeof(T));
    off_ += sizeof(T);
    return v;
  }
  template <class T>
  void getArray(T* out, size_t n, const char* field) {
    if (n > (n_ - off_) / sizeof(T))  // division first: a corrupt count must not overflow n*size
      throw std::runtime_error(what_ + ": truncated while reading " + field + " (need " +
                               std::to_string(n) + " x " + std::to_string(sizeof(T)) +
                               " bytes at offset " + std::to_string(off_) + ", " +
                               std::to_string(n_ - off_) + " left)");
    if (n) std::memcpy(out, p_ + off_, n * sizeof(T));
    off_ += n * sizeof(T);
  }
  std::string getString(const char* field, uint32_t max_len = 4096) {
    const auto len = get<uint32_t>(field);
    if (len > max_len)
      throw std::runtime_error(what_ + ": " + field + " length " + std::to_string(len) +
                               " exceeds " + std::to_string(max_len));
    need(len, field);
    std::string s(p_ + off_, len);
    off_ += len;
    return s;
  }
  std::string getBytes(size_t n, const char* field) {
    need(n, field);
    std::string s(p_ + off_, n);
    off_ += n;
    return s;
  }
  size_t remaining() const { return n_ - off_; }
  size_t offset() const { return off_; }
  const std::string& what() const { return what_; }

 private:
  void need(size_t k, const char* field) const {
    if (k > n_ - off_)
      throw std::runtime_error(what_ + ": truncated while reading " + field + " (need " +
                               std::to_string(k) + " bytes at offset " + std::to_string(off_) +
                               ", " + std::to_string(n_ - off_) + " left)");
  }
  const char* p_;
  size_t n_;
  size_t off_ = 0;
  std::string what_;
};

}  // namespace binio
}  // namespace mlps_skills
