// The project's MJCF files (src/mlps_sim/models), embedded into the library at build time so
// that nodes and tools do not depend on the working directory or an install path.
#pragma once

#include <string>
#include <vector>

namespace mlps_sim {

// Text of models/<name>.xml; throws std::invalid_argument naming the known models.
const std::string& embeddedModel(const std::string& name);
std::vector<std::string> embeddedModelNames();

}  // namespace mlps_sim
