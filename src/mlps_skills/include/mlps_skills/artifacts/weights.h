// Named float tensors in one binary file: the exchange format between the libtorch trainer and
// the libtorch-free consumers (EigenTanhGaussianPolicy, skill servers, artifacts).
//
// File layout (little-endian): magic "MLPSWGT\0", u32 version, u64 total file size, u32 count,
// then per tensor: u32 name length, name, u32 ndim, i64 dims[ndim], f32 data[numel];
// then a u64 checksum over every byte before it.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mlps_skills {

class WeightFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WeightTensor {
  std::vector<int64_t> shape;
  std::vector<float> data;  // row-major (C order), numel = product of shape (1 for a scalar)
  int64_t numel() const;
  int64_t dim(int i) const { return shape.at(static_cast<size_t>(i)); }
};

std::string shapeString(const std::vector<int64_t>& shape);  // "[300, 29]"

class WeightFile {
 public:
  static constexpr uint32_t kVersion = 1;

  // Throws WeightFileError if data.size() does not match the shape or the name is empty.
  void set(const std::string& name, std::vector<int64_t> shape, std::vector<float> data);
  void set(const std::string& name, std::vector<int64_t> shape, const float* data);
  bool has(const std::string& name) const { return tensors_.count(name) != 0; }
  // Throws WeightFileError naming the missing tensor and the names present.
  const WeightTensor& get(const std::string& name) const;
  // get() plus a shape check; the error names the tensor, the expected and the actual shape.
  const WeightTensor& get(const std::string& name, const std::vector<int64_t>& shape) const;
  void erase(const std::string& name) { tensors_.erase(name); }
  const std::map<std::string, WeightTensor>& tensors() const { return tensors_; }
  std::vector<std::string> names(const std::string& prefix = "") const;
  size_t size() const { return tensors_.size(); }
  // A copy holding only the tensors whose name starts with `prefix` (names kept as they are).
  WeightFile subset(const std::string& prefix) const;

  std::string serialize() const;
  // `what` names the source in errors (a path, "checkpoint section 'weights'", ...).
  static WeightFile deserialize(const std::string& bytes, const std::string& what);

  // Atomic (temporary file + rename): a crash never leaves a half-written file under `path`.
  void save(const std::string& path) const;
  // Validates magic, version, size, checksum and every tensor record; throws WeightFileError.
  static WeightFile load(const std::string& path);

  bool operator==(const WeightFile& other) const;

 private:
  std::map<std::string, WeightTensor> tensors_;
};

}  // namespace mlps_skills
