#include "mlps_sim/observation.h"

#include <stdexcept>

namespace mlps_sim {

int ObsLayout::add(const std::string& name, int size) {
  if (has(name)) throw std::invalid_argument("observation layout already has '" + name + "'");
  entries_.push_back({name, size_, size});
  size_ += size;
  return entries_.back().start;
}

bool ObsLayout::has(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return true;
  return false;
}

const LayoutEntry& ObsLayout::entry(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("observation has no entry '" + name + "'; entries: " + known);
}

std::vector<int> ObsLayout::indices(const std::vector<std::string>& names) const {
  std::vector<int> out;
  for (const auto& n : names) {
    const auto& e = entry(n);
    for (int i = 0; i < e.size; ++i) out.push_back(e.start + i);
  }
  return out;
}

bool ObsLayout::operator==(const ObsLayout& o) const {
  if (entries_.size() != o.entries_.size()) return false;
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].name != o.entries_[i].name || entries_[i].size != o.entries_[i].size)
      return false;
  }
  return true;
}

}  // namespace mlps_sim
