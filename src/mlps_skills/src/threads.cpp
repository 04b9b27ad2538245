#include "mlps_skills/threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace mlps_skills {

void useOneComputeThread() {
  torch::set_num_threads(1);
  // Looked up at run time so that the core links against any BLAS that libtorch brings.
  using SetThreads = void (*)(int);
  if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) {
    reinterpret_cast<SetThreads>(f)(1);
  }
}

}  // namespace mlps_skills
