// Process-wide compute settings for training and inference processes. Parallelism comes from
// processes on these machines (docs/architecture.md, "Machine facts"), so each process computes
// on one thread. Generic (no libtorch link): the mlps_* and hps_* tools and nodes call it first.
#pragma once
#include <string>

namespace mlps_sim {

// torch::set_num_threads(1) (looked up at run time, a no-op in a process without libtorch) plus
// OpenBLAS's own pool: libopenblas0-pthread starts one thread per
// core and ignores libtorch's setting, and on two shared cores those threads spin against the
// other processes (measured: bench_mlps_sac 8.0 -> 17.2 updates/s with one BLAS thread, same run).
// Safe to call more than once; a BLAS without openblas_set_num_threads is left alone.
void useOneComputeThread();

// Keeps freed tensor memory in the heap instead of returning it to the kernel. glibc serves
// blocks above its mmap threshold (activations of a 256 x 256 layer are 256 kB) with a fresh
// mmap and trims the heap top on free, so every update paid page faults for the same buffers
// (measured idle, bench_mlps_sac back to back: 67-72 -> 95-110 updates/s, sys time 2.0 -> 0.1 s).
// The cost is that a process's resident size stays at its peak.
void keepFreedMemoryInHeap();

// Both of the above: what every training tool, trainer node and benchmark calls first.
void configureComputeProcess();

// The kernel set OpenBLAS chose for this process ("Haswell", "Cooperlake", ...; set by the
// OPENBLAS_CORETYPE the Makefile and scripts/lib/compute_env.sh export), or "unknown" under another
// BLAS. One seed trains other floats with other kernels (docs/architecture.md, Machine facts), so
// artifacts record it.
std::string blasCoreName();

}  // namespace mlps_sim
