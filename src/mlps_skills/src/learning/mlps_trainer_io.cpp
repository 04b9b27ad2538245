// MlpsTrainer: meta-test, weight export, checkpoint and resume.
#include <ATen/CPUGeneratorImpl.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mlps_sim/settings_diff.h"
#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/checkpoint_swap.h"
#include "mlps_skills/learning/mlps_trainer.h"

namespace mlps_skills {

namespace fs = std::filesystem;

MetaTestResult MlpsTrainer::metaTest(const std::vector<mlps_sim::TaskParams>& tasks,
                                     std::uint64_t seed) {
  return mlps_skills::metaTest(*env_, *policy_, encoder_.get(), spec_, cfg_.mlps.meta_test, tasks,
                               seed, policy_idx_);
}

void MlpsTrainer::describeInputs(SkillMeta& meta) const {
  meta.observation = SkillMeta::entriesOf(env_layout_);
  meta.policy_inputs.clear();
  for (const auto& e : layout_.entries()) meta.policy_inputs.push_back(e.name);
  meta.encoder_inputs.clear();
  if (cfg_.mlps.latent_dim > 0) meta.encoder_inputs = cfg_.mlps.encoder_dims;
}

WeightFile MlpsTrainer::actorWeights() const {
  WeightFile w;
  exportModule(*sac_->actor, "actor.", w);
  setActionScale(w, cfg_.mlps.action_scale);
  return w;
}

WeightFile MlpsTrainer::exportWeights() const {
  WeightFile w = actorWeights();
  if (encoder_) exportModule(*encoder_, "encoder.", w);
  return w;
}

namespace {

std::string rngString(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

// The mlps settings of a checkpoint or config as key -> value, without the keys that may change
// on resume (they do not alter the training trajectory). Keyed by name, so a reformatted config
// file with the same settings still resumes. `in_effect`: the values readMlpsConfig uses,
// defaults included, so spelling out a default (or dropping one) does not block a resume
// either; otherwise the values as written. Throws ConfigError (in_effect) for invalid settings.
mlps_sim::FlatSettings comparableSettings(const YAML::Node& mlps, bool in_effect) {
  const YAML::Node map = mlps && mlps.IsMap() ? mlps : YAML::Node(YAML::NodeType::Map);
  mlps_sim::FlatSettings out;
  if (in_effect) {
    mlps_sim::ConfigReader r(map, "");
    readMlpsConfig(r);
    out = r.valuesRead();
  } else {
    out = mlps_sim::flattenSettings(map);
  }
  // threads changes how an update is computed, not what it computes: a one-core run may go on
  // on two cores (its floats then differ from the uninterrupted run's by rounding).
  mlps_sim::eraseSettings(out,
                          {"iterations", "checkpoint_every", "meta_test", "bounds", "threads"});
  return out;
}

// "key: checkpoint value -> config value" for every setting that differs ("(unset)" if absent).
std::string mlpsSettingsDifference(const YAML::Node& checkpoint, const YAML::Node& config) {
  try {
    return mlps_sim::settingsDifference(comparableSettings(checkpoint, true),
                                        comparableSettings(config, true));
  } catch (const mlps_sim::ConfigError&) {
    // Settings this version no longer reads (an older checkpoint): compare them as written.
    return mlps_sim::settingsDifference(comparableSettings(checkpoint, false),
                                        comparableSettings(config, false));
  }
}

}  // namespace

void MlpsTrainer::saveCheckpoint(const std::string& dir, long csv_rows) const {
  const std::string tmp = stageCheckpoint(dir);
  writeNetsAndState(tmp, csv_rows);
  replay_.save((fs::path(tmp) / "replay.bin").string());
  commitCheckpoint(tmp, dir, checkpointFiles());
}

void MlpsTrainer::writeRestartFiles(const std::string& staged_dir, long csv_rows) const {
  writeNetsAndState(staged_dir, csv_rows);
}

void MlpsTrainer::writeNetsAndState(const std::string& dir_in, long csv_rows) const {
  const fs::path tmp(dir_in);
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
  // What a restart point refills (it carries no replay).
  y << YAML::Key << "replay_sizes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int t = 0; t < replay_.numTasks(); ++t) y << replay_.rl(t).size();
  y << YAML::EndSeq;
  y << YAML::Key << "mlps" << YAML::Value << cfg_.mlps_node;
  y << YAML::EndMap;
  {
    std::ofstream f(tmp / "state.yaml");
    f << y.c_str() << "\n";
    if (!f) throw std::runtime_error("cannot write checkpoint state in " + tmp.string());
  }
}

const std::vector<std::string>& MlpsTrainer::checkpointFiles() {
  static const std::vector<std::string> files = {"nets.pt", "replay.bin", "state.yaml"};
  return files;
}

const std::vector<std::string>& MlpsTrainer::restartFiles() {
  static const std::vector<std::string> files = {"nets.pt", "state.yaml"};
  return files;
}

long MlpsTrainer::loadCheckpoint(const std::string& dir_in) {
  const FoundCheckpoint found = findCheckpoint(dir_in, checkpointFiles());
  if (found.dir.empty())
    throw std::runtime_error("no complete checkpoint in '" + dir_in + "' (nor '" + dir_in +
                             ".prev'): needs nets.pt, replay.bin and state.yaml");
  const fs::path dir(found.dir);
  const YAML::Node st = readNetsAndState(dir.string());
  // Not in the checkpoint: rebuilt from the training tasks, the same as at initialize().
  if (cfg_.mlps.demonstrations.episodes > 0) makeDemonstrations(false);
  replay_ = MultiTaskReplay::load((dir / "replay.bin").string());
  refreshPolicy();
  return st["csv_rows"].as<long>();
}

long MlpsTrainer::loadRestartPoint(const std::string& dir) {
  if (!isCompleteCheckpoint(dir, restartFiles()))
    throw std::runtime_error("no restart point in '" + dir + "': needs nets.pt and state.yaml");
  const YAML::Node st = readNetsAndState(dir);
  refreshPolicy();
  const MlpsConfig& m = cfg_.mlps;
  if (m.demonstrations.episodes > 0) makeDemonstrations(true);
  // Each task's replay is refilled to the size it had, by the restored policy: first the
  // initial collection's prior episodes (into the encoder buffer too, as at initialize()), then
  // posterior episodes. These steps count in the budget like any collection.
  const long env_steps_before = env_steps_;
  const YAML::Node sizes = st["replay_sizes"];
  for (int t = 0; t < m.train_tasks; ++t) {
    const long had = sizes && t < static_cast<int>(sizes.size())
                         ? sizes[t].as<long>()
                         : static_cast<long>(m.initial_steps);
    const long target = std::min<long>(had, m.replay_capacity);
    replay_.encoder(t).clear();
    collect(t, m.initial_steps, true, true);
    const long missing = target - static_cast<long>(replay_.rl(t).size());
    // Posterior episodes for a latent skill; a discrete one has only the prior.
    if (missing > 0) collect(t, static_cast<int>(missing), m.latent_dim == 0, false);
  }
  refill_steps_ = env_steps_ - env_steps_before;
  return st["csv_rows"].as<long>();
}

YAML::Node MlpsTrainer::readNetsAndState(const std::string& dir_in) {
  const fs::path dir(dir_in);
  YAML::Node st = YAML::LoadFile((dir / "state.yaml").string());
  const std::string difference = mlpsSettingsDifference(st["mlps"], cfg_.mlps_node);
  if (!difference.empty())
    throw std::runtime_error(
        "checkpoint '" + dir.string() + "' was written with different mlps settings (" +
        difference +
        "); resume needs the same config (only iterations, checkpoint_every, meta_test, bounds, "
        "threads may change)");
  iteration_ = st["iteration"].as<int>();
  env_steps_ = st["env_steps"].as<long>();
  train_steps_ = st["train_steps"].as<long>();
  std::istringstream rs(st["rng"].as<std::string>());
  rs >> rng_;
  train_tasks_.clear();
  for (const auto& t : st["train_tasks"]) train_tasks_.push_back(t.as<std::vector<double>>());
  if (static_cast<int>(train_tasks_.size()) != cfg_.mlps.train_tasks)
    throw std::runtime_error("checkpoint has " + std::to_string(train_tasks_.size()) +
                             " training tasks, config says " +
                             std::to_string(cfg_.mlps.train_tasks));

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
  return st;
}

}  // namespace mlps_skills
