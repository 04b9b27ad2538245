#include "mlps_sim/common/threads.h"

#include <dlfcn.h>
#include <malloc.h>

namespace mlps_sim {

void useOneComputeThread() {
  // Both looked up at run time: mlps_sim does not link libtorch (a process that computes with
  // it has it loaded: torch::set_num_threads is at::set_num_threads), and the core links against
  // any BLAS that libtorch brings.
  using SetThreads = void (*)(int);
  if (void* f = dlsym(RTLD_DEFAULT, "_ZN2at15set_num_threadsEi")) {
    reinterpret_cast<SetThreads>(f)(1);
  }
  if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) {
    reinterpret_cast<SetThreads>(f)(1);
  }
}

std::string blasCoreName() {
  using CoreName = char* (*)();
  if (void* f = dlsym(RTLD_DEFAULT, "openblas_get_corename")) {
    if (const char* name = reinterpret_cast<CoreName>(f)()) return name;
  }
  return "unknown";
}

void keepFreedMemoryInHeap() {
  // 32 MiB is glibc's largest mmap threshold on 64-bit; no tensor of the paper's sizes is larger.
  constexpr int kMmapThreshold = 32 << 20;
  constexpr int kTrimThreshold = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

void configureComputeProcess() {
  useOneComputeThread();
  keepFreedMemoryInHeap();
}

}  // namespace mlps_sim
