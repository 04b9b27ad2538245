// MlpsTrainer: meta-test, weight export, checkpoint and resume.
#include <ATen/CPUGeneratorImpl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mlps_skills/mlps_trainer.h"
#include "mlps_skills/torch_weights.h"

namespace mlps_skills {

namespace fs = std::filesystem;

Posterior MlpsTrainer::inferFromEpisodes(const std::vector<Episode>& eps) {
  torch::NoGradGuard ng;
  if (cfg_.mlps.encoder == "sequential") {
    const Episode& e = eps.back();
    std::vector<float> r(static_cast<size_t>(e.steps) * ctx_dim_);
    contextRows(e, r.data());
    return encoder_->encode(sequenceContext(r, e.steps));
  }
  int n = 0;
  for (const auto& e : eps) n += e.steps;
  torch::Tensor ctx = torch::empty({1, n, ctx_dim_});
  float* p = ctx.data_ptr<float>();
  for (const auto& e : eps) {
    contextRows(e, p);
    p += static_cast<size_t>(e.steps) * ctx_dim_;
  }
  return encoder_->encode(ctx);
}

MetaTestResult MlpsTrainer::metaTest(const std::vector<mlps_sim::TaskParams>& tasks,
                                     std::uint64_t seed) {
  // Own rng and generator: a periodic meta-test must not change the training run.
  std::mt19937_64 rng(seed);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  const MlpsConfig& m = cfg_.mlps;
  const bool det = m.meta_test.deterministic;
  MetaTestResult res;
  for (const auto& params : tasks) {
    MetaTestTask mt;
    mt.params = params;
    std::vector<float> z;
    if (m.latent_dim > 0) {
      std::vector<Episode> context;
      z = priorSample(gen);
      for (int k = 0; k < m.meta_test.context_episodes; ++k) {
        context.push_back(rollout(*env_, params, rng(), *policy_, z, det, rng, env_->horizon()));
        Posterior p = inferFromEpisodes(context);
        torch::Tensor zs = k + 1 < m.meta_test.context_episodes ? samplePosterior(p, gen) : p.mu;
        zs = zs.reshape({-1}).contiguous();
        z.assign(zs.data_ptr<float>(), zs.data_ptr<float>() + zs.numel());
      }
      mt.z.assign(z.begin(), z.end());
    }
    Episode e = rollout(*env_, params, rng(), *policy_, z, det, rng, env_->horizon());
    mt.ret = e.ret;
    mt.success = e.success;
    mt.steps = e.steps;
    res.mean_return += e.ret;
    res.success_rate += e.success ? 1.0 : 0.0;
    res.tasks.push_back(mt);
  }
  if (!tasks.empty()) {
    res.mean_return /= static_cast<double>(tasks.size());
    res.success_rate /= static_cast<double>(tasks.size());
  }
  return res;
}

WeightFile MlpsTrainer::exportWeights() const {
  WeightFile w;
  exportModule(*sac_->actor, "actor.", w);
  if (encoder_) exportModule(*encoder_, "encoder.", w);
  return w;
}

namespace {

std::string rngString(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

// The config keys that may change on resume (they do not alter the training trajectory).
YAML::Node comparable(const YAML::Node& mlps) {
  YAML::Node n = YAML::Clone(mlps);
  if (n.IsMap())
    for (const char* k : {"iterations", "checkpoint_every", "meta_test", "bounds"}) n.remove(k);
  return n;
}

}  // namespace

void MlpsTrainer::saveCheckpoint(const std::string& dir, long csv_rows) const {
  const fs::path final_dir(dir);
  const fs::path tmp = final_dir.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);

  torch::serialize::OutputArchive ar;
  auto put = [&](const std::string& name, const torch::nn::Module& mod) {
    torch::serialize::OutputArchive sub;
    mod.save(sub);
    ar.write(name, sub);
  };
  for (auto& [name, mod] : sac_->modules()) put(name, *mod);
  for (auto& [name, opt] : sac_->optimizers()) {
    torch::serialize::OutputArchive sub;
    opt->save(sub);
    ar.write(name, sub);
  }
  ar.write("sac_gen", sac_->generator().get_state());
  ar.write("enc_gen", gen_.get_state());
  if (encoder_) {
    put("encoder", *encoder_);
    put("target_encoder", *target_encoder_);
    ar.write("nce_w", nce_w_);
    torch::serialize::OutputArchive sub;
    encoder_opt_->save(sub);
    ar.write("encoder_opt", sub);
  }
  ar.save_to((tmp / "nets.pt").string());
  replay_.save((tmp / "replay.bin").string());

  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "iteration" << YAML::Value << iteration_;
  y << YAML::Key << "env_steps" << YAML::Value << env_steps_;
  y << YAML::Key << "train_steps" << YAML::Value << train_steps_;
  y << YAML::Key << "csv_rows" << YAML::Value << csv_rows;
  y << YAML::Key << "rng" << YAML::Value << rngString(rng_);
  y << YAML::Key << "train_tasks" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : train_tasks_) y << YAML::Flow << t;
  y << YAML::EndSeq;
  y << YAML::Key << "mlps" << YAML::Value << cfg_.mlps_node;
  y << YAML::EndMap;
  {
    std::ofstream f(tmp / "state.yaml");
    f << y.c_str() << "\n";
    if (!f) throw std::runtime_error("cannot write checkpoint state in " + tmp.string());
  }
  // Swap in: the previous checkpoint stays readable as <dir>.old until the new one is in place.
  const fs::path old = final_dir.string() + ".old";
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(tmp, final_dir);
  fs::remove_all(old);
}

long MlpsTrainer::loadCheckpoint(const std::string& dir_in) {
  fs::path dir(dir_in);
  if (!fs::exists(dir / "state.yaml") && fs::exists(dir_in + ".old/state.yaml")) dir = dir_in + ".old";
  if (!fs::exists(dir / "state.yaml"))
    throw std::runtime_error("no checkpoint in '" + dir_in + "' (missing state.yaml)");
  YAML::Node st = YAML::LoadFile((dir / "state.yaml").string());
  if (YAML::Dump(comparable(st["mlps"])) != YAML::Dump(comparable(cfg_.mlps_node)))
    throw std::runtime_error("checkpoint '" + dir.string() +
                             "' was written with different mlps settings; resume needs the same "
                             "config (only iterations, checkpoint_every, meta_test, bounds may change)");
  iteration_ = st["iteration"].as<int>();
  env_steps_ = st["env_steps"].as<long>();
  train_steps_ = st["train_steps"].as<long>();
  std::istringstream rs(st["rng"].as<std::string>());
  rs >> rng_;
  train_tasks_.clear();
  for (const auto& t : st["train_tasks"]) train_tasks_.push_back(t.as<std::vector<double>>());
  if (static_cast<int>(train_tasks_.size()) != cfg_.mlps.train_tasks)
    throw std::runtime_error("checkpoint has " + std::to_string(train_tasks_.size()) +
                             " training tasks, config says " + std::to_string(cfg_.mlps.train_tasks));

  torch::serialize::InputArchive ar;
  ar.load_from((dir / "nets.pt").string());
  auto get = [&](const std::string& name, torch::nn::Module& mod) {
    torch::serialize::InputArchive sub;
    ar.read(name, sub);
    mod.load(sub);
  };
  for (auto& [name, mod] : sac_->modules()) get(name, *mod);
  for (auto& [name, opt] : sac_->optimizers()) {
    torch::serialize::InputArchive sub;
    ar.read(name, sub);
    opt->load(sub);
  }
  torch::Tensor g;
  ar.read("sac_gen", g);
  sac_->generator().set_state(g);
  ar.read("enc_gen", g);
  gen_.set_state(g);
  if (encoder_) {
    get("encoder", *encoder_);
    get("target_encoder", *target_encoder_);
    torch::Tensor w;
    ar.read("nce_w", w);
    {
      torch::NoGradGuard ng;
      nce_w_.copy_(w);
    }
    torch::serialize::InputArchive sub;
    ar.read("encoder_opt", sub);
    encoder_opt_->load(sub);
  }
  replay_ = MultiTaskReplay::load((dir / "replay.bin").string());
  refreshPolicy();
  return st["csv_rows"].as<long>();
}

}  // namespace mlps_skills
