// Data-path benchmarks of mlps_skills, each beside a baseline measured in the same run:
//   dtw.ns_per_cell          exact DTW, 400 x 400 steps, 2 dims (target <= 3)
//   dtw.naive_ns_per_cell    baseline: the textbook full-table recurrence on Eigen rows
//   policy.sample_us         one action from a 2 x 300 tanh-Gaussian actor, obs 27 + z 2, act 8,
//                            batch 1, through EigenTanhGaussianPolicy (target <= 10)
//   policy.torch_sample_us   baseline: the same actor as lrl's libtorch TanhGaussianActor under
//                            torch::NoGradGuard
//   replay.bytes_per_transition   memory per stored transition, obs 27, act 8
//   replay.sample_ns_per_row      uniform sampling into a batch of 256 rows
//   blas.sgemm_gflops        single-core SGEMM peak at 256 x 300 x 300: the best of cblas (the
//                            BLAS libtorch is linked to, looked up at run time) and Eigen;
//                            blas.cblas_sgemm_gflops and blas.eigen_sgemm_gflops print each.
// One thread everywhere (torch::set_num_threads(1); run with OPENBLAS_NUM_THREADS=1).
#include <dlfcn.h>
#include <torch/torch.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "mlps_skills/analysis/dtw.h"
#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/networks.h"
#include "mlps_skills/learning/replay_buffer.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `reps` timings of f() run `inner` times, in seconds per call. The machine is shared
// (load average often far above the 2 cores): many short windows, of which some run undisturbed,
// give stable minima where long averages do not.
template <class F>
double bestOf(int reps, int inner, F f) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    for (int i = 0; i < inner; ++i) f();
    best = std::min(best, (now() - t0) / inner);
  }
  return best;
}

volatile double g_sink = 0;  // keeps results alive

double naiveDtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const long n = a.rows(), m = b.rows();
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n + 1, m + 1, INFINITY);
  D(0, 0) = 0;
  for (long i = 1; i <= n; ++i)
    for (long j = 1; j <= m; ++j)
      D(i, j) = (a.row(i - 1) - b.row(j - 1)).norm() +
                std::min({D(i - 1, j), D(i, j - 1), D(i - 1, j - 1)});
  return D(n, m);
}

void benchDtw() {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n;
  Eigen::MatrixXd a(400, 2), b(400, 2);
  for (int t = 0; t < 400; ++t) a.row(t) << n(rng), n(rng), b.row(t) << n(rng), n(rng);
  std::vector<double> scratch;
  const double cells = 400.0 * 400.0;
  const double fast = bestOf(300, 1, [&] { g_sink = g_sink + mlps_skills::dtw(a, b, scratch); });
  const double naive = bestOf(100, 1, [&] { g_sink = g_sink + naiveDtw(a, b); });
  std::printf("BENCH dtw.ns_per_cell %.2f ns\n", fast / cells * 1e9);
  std::printf("BENCH dtw.naive_ns_per_cell %.2f ns\n", naive / cells * 1e9);
}

void benchPolicy() {
  const int obs = 27, z = 2, act = 8;
  torch::manual_seed(0);
  mlps_skills::TanhGaussianActor actor(obs, z, act, std::vector<int>{300, 300});
  actor->setNormalizer(torch::randn({obs}), torch::rand({obs}) + 0.5);
  mlps_skills::WeightFile w;
  mlps_skills::exportModule(*actor, "actor.", w);
  mlps_skills::EigenTanhGaussianPolicy policy(w);
  std::mt19937_64 rng(2);
  std::vector<float> o(obs, 0.3f), zz(z, -0.2f);
  const double eigen_s = bestOf(300, 20, [&] {
    o[0] += 1e-3f;  // a new observation each step
    g_sink = g_sink + policy.act(o.data(), zz.data(), false, rng)[0];
  });
  torch::NoGradGuard no_grad;
  auto gen = at::detail::createCPUGenerator(3);
  torch::Tensor to = torch::full({1, obs}, 0.3f), tz = torch::full({1, z}, -0.2f);
  const double torch_s = bestOf(100, 5, [&] {
    auto out = actor->forward(to, tz, false, gen);
    g_sink = g_sink + out.action[0][0].item<float>();
  });
  std::printf("BENCH policy.sample_us %.2f us\n", eigen_s * 1e6);
  std::printf("BENCH policy.torch_sample_us %.2f us\n", torch_s * 1e6);
}

void benchReplay() {
  const int obs = 27, act = 8, cap = 100000;
  mlps_skills::TaskReplay buf(obs, act, cap);
  std::vector<float> o(obs, 1.0f), a(act, 0.5f);
  for (int i = 0; i < cap; ++i) buf.add(o.data(), a.data(), 1.0f, o.data(), false);
  std::printf("BENCH replay.bytes_per_transition %.1f bytes\n",
              double(buf.memoryBytes()) / double(cap));
  mlps_skills::TransitionBatch batch;
  batch.resize(256, obs, act);
  std::mt19937_64 rng(4);
  const double s = bestOf(200, 5, [&] { buf.sample(256, rng, batch); });
  std::printf("BENCH replay.sample_ns_per_row %.1f ns\n", s / 256 * 1e9);
}

using SgemmFn = void (*)(int, int, int, int, int, int, float, const float*, int, const float*, int,
                         float, float*, int);

void benchSgemm() {
  const int M = 256, K = 300, N = 300;
  const double flops = 2.0 * M * K * N;
  Eigen::MatrixXf A = Eigen::MatrixXf::Random(M, K), B = Eigen::MatrixXf::Random(K, N), C(M, N);
  const double eigen_s = bestOf(60, 1, [&] {
    C.noalias() = A * B;
    g_sink = g_sink + C(0, 0);
  });
  const double eigen_gf = flops / eigen_s * 1e-9;
  double cblas_gf = 0;
  // libtorch already loaded the system BLAS (OpenBLAS via update-alternatives); look it up rather
  // than link it, so the benchmark builds on machines without the BLAS dev package.
  void* lib = dlopen("libblas.so.3", RTLD_NOW | RTLD_NOLOAD);
  if (!lib) lib = dlopen("libblas.so.3", RTLD_NOW);
  auto sgemm = lib ? reinterpret_cast<SgemmFn>(dlsym(lib, "cblas_sgemm")) : nullptr;
  // OpenBLAS read OPENBLAS_NUM_THREADS when it was loaded; force one thread in any case.
  if (auto set =
          lib ? reinterpret_cast<void (*)(int)>(dlsym(lib, "openblas_set_num_threads")) : nullptr)
    set(1);
  if (sgemm) {
    // CblasColMajor = 102, CblasNoTrans = 111.
    const double s = bestOf(60, 1, [&] {
      sgemm(102, 111, 111, M, N, K, 1.0f, A.data(), M, B.data(), K, 0.0f, C.data(), M);
      g_sink = g_sink + C(0, 0);
    });
    cblas_gf = flops / s * 1e-9;
    std::printf("BENCH blas.cblas_sgemm_gflops %.2f GFLOP/s\n", cblas_gf);
  } else {
    std::printf("bench: cblas_sgemm not found in libblas.so.3; reporting Eigen only\n");
  }
  std::printf("BENCH blas.eigen_sgemm_gflops %.2f GFLOP/s\n", eigen_gf);
  std::printf("BENCH blas.sgemm_gflops %.2f GFLOP/s\n", std::max(eigen_gf, cblas_gf));
}

}  // namespace

int main() {
  torch::set_num_threads(1);
  benchDtw();
  benchPolicy();
  benchReplay();
  benchSgemm();
  return 0;
}
