# Writes a .cpp that holds every models/*.xml as a string (see include/mlps_sim/models.h).
# Usage: cmake -DMODELS_DIR=... -DOUT=... -P embed_models.cmake
file(GLOB model_files "${MODELS_DIR}/*.xml")
list(SORT model_files)
set(body "")
foreach(f ${model_files})
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "    {\"${name}\", R\"MJCF_EMBED(${text})MJCF_EMBED\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from src/mlps_sim/models by cmake/embed_models.cmake. Do not edit.
#include \"mlps_sim/models.h\"

#include <map>
#include <stdexcept>

namespace mlps_sim {
namespace {
const std::map<std::string, std::string>& models() {
  static const std::map<std::string, std::string> m = {
${body}  };
  return m;
}
}  // namespace

const std::string& embeddedModel(const std::string& name) {
  auto it = models().find(name);
  if (it == models().end()) {
    std::string known;
    for (const auto& kv : models()) known += (known.empty() ? \"\" : \", \") + kv.first;
    throw std::invalid_argument(\"no embedded model '\" + name + \"'; known: \" + known);
  }
  return it->second;
}

std::vector<std::string> embeddedModelNames() {
  std::vector<std::string> out;
  for (const auto& kv : models()) out.push_back(kv.first);
  return out;
}

}  // namespace mlps_sim
")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
