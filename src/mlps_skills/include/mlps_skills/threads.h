#pragma once
// One compute thread per process (parallelism comes from processes on these machines).
namespace mlps_skills {

// torch::set_num_threads(1) plus OpenBLAS's own pool: libopenblas0-pthread starts one thread per
// core and ignores libtorch's setting, and on two shared cores those threads spin against the
// other processes (measured: bench_mlps_sac 8.0 -> 17.2 updates/s with one BLAS thread, same run).
// Safe to call more than once; a BLAS without openblas_set_num_threads is left alone.
void useOneComputeThread();

}  // namespace mlps_skills
