#include "mlps_sim/mujoco_handles.h"

#include <stdexcept>

namespace mlps_sim {

ModelPtr loadModelFromString(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* file = "scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, file, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw std::runtime_error("MuJoCo VFS: cannot allocate the scene file");
  }
  int idx = mj_findFileVFS(&vfs, file);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[idx]));
  char err[1024] = {0};
  mjModel* m = mj_loadXML(file, &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("MuJoCo could not compile the scene: ") + err);
  return ModelPtr(m);
}

DataPtr makeData(const mjModel* model) {
  mjData* d = mj_makeData(model);
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

int requireId(const mjModel* model, mjtObj type, const std::string& name) {
  int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model has no object named '" + name + "'");
  return id;
}

}  // namespace mlps_sim
