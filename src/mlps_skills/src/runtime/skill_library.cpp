#include "mlps_skills/runtime/skill_library.h"

#include <algorithm>
#include <stdexcept>

namespace mlps_skills {

SkillLibrary SkillLibrary::fromYaml(const YAML::Node& list, const std::string& path) {
  if (!list || !list.IsSequence() || list.size() == 0) {
    throw mlps_sim::ConfigError("config key '" + path +
                                "' must be a non-empty list of skills ({name, kind, ...})");
  }
  SkillLibrary lib;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = path + "[" + std::to_string(i) + "]";
    mlps_sim::ConfigReader entry(list[i], where);
    std::string kind = "scripted";
    if (entry.has("kind")) {
      try {
        kind = list[i]["kind"].as<std::string>();
      } catch (const YAML::Exception&) {
        entry.fail("kind", "?", "a string: " + mlps_sim::joinStrings(skillRegistry().names()));
      }
    }
    if (!skillRegistry().contains(kind)) {
      entry.fail("kind", kind, "allowed: " + mlps_sim::joinStrings(skillRegistry().names()));
    }
    lib.add(skillRegistry().create(kind, entry));
  }
  return lib;
}

SkillLibrary SkillLibrary::fromString(const std::string& yaml, const std::string& path) {
  try {
    return fromYaml(YAML::Load(yaml), path);
  } catch (const YAML::Exception& e) {
    throw mlps_sim::ConfigError("config '" + path + "': " + e.what());
  }
}

void SkillLibrary::add(std::unique_ptr<Skill> skill) {
  if (!skill) throw std::invalid_argument("SkillLibrary::add: null skill");
  validateInfo(skill->info());
  const std::string& name = skill->info().name;
  for (const auto& s : skills_) {
    if (s->info().name == name) {
      throw std::invalid_argument("skill library already has a skill named '" + name + "'");
    }
  }
  skills_.push_back(std::move(skill));
}

Skill& SkillLibrary::at(int k) {
  return const_cast<Skill&>(static_cast<const SkillLibrary&>(*this).at(k));
}

const Skill& SkillLibrary::at(int k) const {
  if (k < 0 || k >= size()) {
    throw std::out_of_range("skill index k = " + std::to_string(k) + " is outside [0, " +
                            std::to_string(size()) + ")");
  }
  return *skills_[k];
}

int SkillLibrary::index(const std::string& name) const {
  for (int k = 0; k < size(); ++k)
    if (skills_[k]->info().name == name) return k;
  throw std::invalid_argument("no skill named '" + name +
                              "'; skills: " + mlps_sim::joinStrings(names()));
}

std::vector<std::string> SkillLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& s : skills_) out.push_back(s->info().name);
  return out;
}

std::vector<SkillInfo> SkillLibrary::infos() const {
  std::vector<SkillInfo> out;
  for (const auto& s : skills_) out.push_back(s->info());
  return out;
}

int SkillLibrary::maxZDim() const {
  int m = 0;
  for (const auto& s : skills_) m = std::max(m, s->info().z_dim);
  return m;
}

void SkillLibrary::bind(const mlps_sim::ObsLayout& layout) {
  for (auto& s : skills_) s->bind(layout);
}

}  // namespace mlps_skills
