// The weights digest of skill and HPS artifacts: SHA-256 (FIPS 180-4) of the weights file's
// bytes, written at save into skill.yaml (`weights.sha256`) or hps.yaml (`weights.sha256`) and
// checked on load, so a corrupted file (a flipped bit that the file's own checksum or, for
// libtorch's weights.pt, nothing catches) and weights copied from another artifact of the same
// shapes are both refused. scripts/stamp_digest.py writes the same digest (hashlib.sha256).
#pragma once

#include <cstddef>
#include <string>

namespace mlps_skills {

// 64 lowercase hex digits.
std::string sha256Hex(const void* data, std::size_t n);
inline std::string sha256Hex(const std::string& bytes) {
  return sha256Hex(bytes.data(), bytes.size());
}

// True for exactly 64 lowercase hex digits (what sha256Hex returns).
bool isSha256Hex(const std::string& s);

// The error text for a weights file whose digest is not the recorded one: names the file, the
// yaml that records it, the expected and the actual digest.
std::string digestMismatch(const std::string& weights_file, const std::string& yaml_file,
                           const std::string& expected, const std::string& actual);

}  // namespace mlps_skills
