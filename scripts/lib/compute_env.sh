# Sourced by the scripts that train, evaluate or benchmark (after their cd to the repository root):
# the process environment every run of this repository assumes (docs/architecture.md, "Machine facts").
# - Debian's python3 and tools first (a pyenv shim would shadow them).
# - One BLAS / OpenMP thread per process: parallelism comes from processes.
# - OpenBLAS's Haswell (AVX2) kernels on every x86-64 CPU that has them. OpenBLAS picks its kernels
#   per CPU at load time, and the AVX-512 ones (Cooperlake, SkylakeX) sum in another order: same
#   seed, other floats, and an RL run then drifts (the goal learning test: meta-test 0.65 with
#   Haswell kernels, 0.30 with Cooperlake's on the same AMD EPYC). With Haswell's that test gives
#   its recorded 0.65 exactly on the AVX-512 machine too (the one cross-machine check made). Set
#   OPENBLAS_CORETYPE to override.
export PATH=/usr/bin:/bin:$PATH
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
export OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-Haswell}
