// RAII ownership of MuJoCo's C structs, and loading a model from MJCF text in memory
// (MuJoCo 2.2 has no model-editing API, so scenes are generated as text).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace mlps_sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text; throws std::runtime_error with MuJoCo's message on failure.
ModelPtr loadModelFromString(const std::string& xml);
DataPtr makeData(const mjModel* model);

// Id of a named object, throwing std::runtime_error naming it when absent.
int requireId(const mjModel* model, mjtObj type, const std::string& name);

}  // namespace mlps_sim
