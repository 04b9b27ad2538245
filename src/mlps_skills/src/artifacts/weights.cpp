#include "mlps_skills/artifacts/weights.h"

#include <cmath>
#include <cstring>

#include "artifacts/binary_io.h"

namespace mlps_skills {
namespace {

constexpr char kMagic[8] = {'M', 'L', 'P', 'S', 'W', 'G', 'T', '\0'};
constexpr int kMaxDims = 8;
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 4;

}  // namespace

int64_t WeightTensor::numel() const {
  int64_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

std::string shapeString(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

void WeightFile::set(const std::string& name, std::vector<int64_t> shape, std::vector<float> data) {
  if (name.empty()) throw WeightFileError("weight tensor name must not be empty");
  if (shape.size() > static_cast<size_t>(kMaxDims))
    throw WeightFileError("weight tensor '" + name + "': " + std::to_string(shape.size()) +
                          " dims, at most " + std::to_string(kMaxDims) + " allowed");
  WeightTensor t{std::move(shape), std::move(data)};
  for (auto d : t.shape)
    if (d < 0)
      throw WeightFileError("weight tensor '" + name + "': negative dim in shape " +
                            shapeString(t.shape));
  if (t.numel() != static_cast<int64_t>(t.data.size()))
    throw WeightFileError("weight tensor '" + name + "': shape " + shapeString(t.shape) +
                          " needs " + std::to_string(t.numel()) + " values, got " +
                          std::to_string(t.data.size()));
  tensors_[name] = std::move(t);
}

void WeightFile::set(const std::string& name, std::vector<int64_t> shape, const float* data) {
  int64_t n = 1;
  for (auto d : shape) n *= d;
  if (n < 0) n = 0;
  set(name, std::move(shape), std::vector<float>(data, data + n));
}

const WeightTensor& WeightFile::get(const std::string& name) const {
  auto it = tensors_.find(name);
  if (it == tensors_.end()) {
    std::string known;
    for (const auto& kv : tensors_) known += (known.empty() ? "" : ", ") + kv.first;
    throw WeightFileError("weight tensor '" + name + "' is missing; present: " +
                          (known.empty() ? std::string("(none)") : known));
  }
  return it->second;
}

const WeightTensor& WeightFile::get(const std::string& name,
                                    const std::vector<int64_t>& shape) const {
  const auto& t = get(name);
  if (t.shape != shape)
    throw WeightFileError("weight tensor '" + name + "' has shape " + shapeString(t.shape) +
                          ", expected " + shapeString(shape));
  return t;
}

std::vector<std::string> WeightFile::names(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& kv : tensors_)
    if (kv.first.compare(0, prefix.size(), prefix) == 0) out.push_back(kv.first);
  return out;
}

WeightFile WeightFile::subset(const std::string& prefix) const {
  WeightFile out;
  for (const auto& kv : tensors_)
    if (kv.first.compare(0, prefix.size(), prefix) == 0) out.tensors_[kv.first] = kv.second;
  return out;
}

bool WeightFile::operator==(const WeightFile& other) const {
  if (tensors_.size() != other.tensors_.size()) return false;
  for (const auto& kv : tensors_) {
    auto it = other.tensors_.find(kv.first);
    if (it == other.tensors_.end() || it->second.shape != kv.second.shape) return false;
    // Bitwise, so NaN payloads and -0 round-trip checks are exact.
    if (std::memcmp(it->second.data.data(), kv.second.data.data(),
                    kv.second.data.size() * sizeof(float)) != 0)
      return false;
  }
  return true;
}

std::string WeightFile::serialize() const {
  binio::Writer w;
  w.putArray(kMagic, 8);
  w.put<uint32_t>(kVersion);
  w.put<uint64_t>(0);  // total size, patched below
  w.put<uint32_t>(static_cast<uint32_t>(tensors_.size()));
  for (const auto& kv : tensors_) {
    w.putString(kv.first);
    w.put<uint32_t>(static_cast<uint32_t>(kv.second.shape.size()));
    w.putArray(kv.second.shape.data(), kv.second.shape.size());
    w.putArray(kv.second.data.data(), kv.second.data.size());
  }
  std::string& b = w.bytes();
  const uint64_t total = b.size() + sizeof(uint64_t);
  std::memcpy(&b[12], &total, sizeof(total));
  const uint64_t sum = binio::fnv1a64(b.data(), b.size());
  w.put<uint64_t>(sum);
  return std::move(w.bytes());
}

WeightFile WeightFile::deserialize(const std::string& bytes, const std::string& what) {
  try {
    if (bytes.size() < kHeaderBytes + sizeof(uint64_t))
      throw WeightFileError(what + ": truncated weight file (" + std::to_string(bytes.size()) +
                            " bytes, the header alone needs " +
                            std::to_string(kHeaderBytes + sizeof(uint64_t)) + ")");
    binio::Reader r(bytes.data(), bytes.size(), what);
    char magic[8];
    r.getArray(magic, 8, "magic");
    if (std::memcmp(magic, kMagic, 8) != 0)
      throw WeightFileError(what + ": not a weight file (bad magic; expected \"MLPSWGT\")");
    const auto version = r.get<uint32_t>("version");
    if (version != kVersion)
      throw WeightFileError(what + ": weight file version " + std::to_string(version) +
                            " is not supported (this build reads version " +
                            std::to_string(kVersion) + ")");
    const auto total = r.get<uint64_t>("size");
    if (total > bytes.size())
      throw WeightFileError(what + ": truncated weight file (" + std::to_string(bytes.size()) +
                            " of " + std::to_string(total) + " bytes)");
    if (total < bytes.size())
      throw WeightFileError(what + ": weight file has " + std::to_string(bytes.size() - total) +
                            " trailing bytes after its recorded size " + std::to_string(total));
    uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - sizeof(uint64_t), sizeof(stored));
    if (binio::fnv1a64(bytes.data(), bytes.size() - sizeof(uint64_t)) != stored)
      throw WeightFileError(what + ": weight file checksum mismatch (the file is corrupt)");
    // Past the checksum, a malformed record means a writer bug, still reported precisely.
    binio::Reader body(bytes.data(), bytes.size() - sizeof(uint64_t), what);
    body.getArray(magic, 8, "magic");
    body.get<uint32_t>("version");
    body.get<uint64_t>("size");
    const auto count = body.get<uint32_t>("tensor count");
    WeightFile out;
    for (uint32_t i = 0; i < count; ++i) {
      const std::string name = body.getString("tensor name");
      const auto ndim = body.get<uint32_t>("tensor ndim");
      if (ndim > static_cast<uint32_t>(kMaxDims))
        throw WeightFileError(what + ": tensor '" + name + "' has " + std::to_string(ndim) +
                              " dims (at most " + std::to_string(kMaxDims) + ")");
      std::vector<int64_t> shape(ndim);
      body.getArray(shape.data(), ndim, "tensor shape");
      int64_t n = 1;
      for (auto d : shape) {
        if (d < 0 || (d > 0 && n > static_cast<int64_t>(bytes.size()) / d))
          throw WeightFileError(what + ": tensor '" + name + "' has impossible shape " +
                                shapeString(shape));
        n *= d;
      }
      std::vector<float> data(static_cast<size_t>(n));
      body.getArray(data.data(), data.size(), "tensor data");
      if (out.has(name)) throw WeightFileError(what + ": tensor '" + name + "' appears twice");
      out.set(name, std::move(shape), std::move(data));
    }
    if (body.remaining() != 0)
      throw WeightFileError(what + ": " + std::to_string(body.remaining()) +
                            " unexplained bytes after the last tensor");
    return out;
  } catch (const WeightFileError&) {
    throw;
  } catch (const std::runtime_error& e) {  // Reader's truncation errors
    throw WeightFileError(e.what());
  }
}

void WeightFile::save(const std::string& path) const {
  try {
    binio::atomicWriteFile(path, serialize());
  } catch (const std::runtime_error& e) {
    throw WeightFileError(std::string("saving weights: ") + e.what());
  }
}

WeightFile WeightFile::load(const std::string& path) {
  std::string bytes;
  try {
    bytes = binio::readFile(path);
  } catch (const std::runtime_error& e) {
    throw WeightFileError(std::string("weight file: ") + e.what());
  }
  return deserialize(bytes, "weight file '" + path + "'");
}

}  // namespace mlps_skills
