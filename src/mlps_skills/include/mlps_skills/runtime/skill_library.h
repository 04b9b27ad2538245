// The ordered skill set of a TPAMDP / skill_server: the list order defines the discrete action k.
// Built from a YAML list whose entries are handed to skillRegistry() by their `kind`.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

class SkillLibrary {
 public:
  SkillLibrary() = default;
  SkillLibrary(SkillLibrary&&) = default;
  SkillLibrary& operator=(SkillLibrary&&) = default;

  // `list` is a YAML sequence of maps, e.g.
  //   - {name: doorway, kind: scripted, controller: doorway, duration: 150}
  //   - {name: box, kind: learned, artifact: skills/box}
  // `path` names the list in errors ("skills"). Kind defaults to scripted.
  static SkillLibrary fromYaml(const YAML::Node& list, const std::string& path = "skills");
  static SkillLibrary fromString(const std::string& yaml, const std::string& path = "skills");

  // Appends skill k = size(); throws std::invalid_argument on a duplicate name.
  void add(std::unique_ptr<Skill> skill);

  int size() const { return static_cast<int>(skills_.size()); }
  bool empty() const { return skills_.empty(); }
  // Throws std::out_of_range naming k and the library size.
  Skill& at(int k);
  const Skill& at(int k) const;
  const SkillInfo& info(int k) const { return at(k).info(); }
  // k of a skill by name; throws std::invalid_argument listing the names.
  int index(const std::string& name) const;
  std::vector<std::string> names() const;
  std::vector<SkillInfo> infos() const;
  // Largest z_dim over the skills (the width of a shared continuous head).
  int maxZDim() const;
  void bind(const mlps_sim::ObsLayout& layout);

 private:
  std::vector<std::unique_ptr<Skill>> skills_;
};

}  // namespace mlps_skills
