// Observation vectors with a named layout, so consumers pick dims by name ("x", "proprio", ...).
#pragma once

#include <string>
#include <vector>

namespace mlps_sim {

struct LayoutEntry {
  std::string name;
  int start = 0;
  int size = 0;
};

class ObsLayout {
 public:
  // Appends a named slice and returns its start offset.
  int add(const std::string& name, int size);
  int size() const { return size_; }
  const std::vector<LayoutEntry>& entries() const { return entries_; }
  bool has(const std::string& name) const;
  // Throws std::invalid_argument naming the unknown entry and the known ones.
  const LayoutEntry& entry(const std::string& name) const;
  // Indices of the named slices, concatenated in the given order.
  std::vector<int> indices(const std::vector<std::string>& names) const;
  bool operator==(const ObsLayout& other) const;

 private:
  std::vector<LayoutEntry> entries_;
  int size_ = 0;
};

}  // namespace mlps_sim
