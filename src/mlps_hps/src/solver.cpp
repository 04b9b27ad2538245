#include "mlps_hps/solver.h"

#include <stdexcept>

#include "mlps_hps/tpamdp.h"
#include "mlps_skills/runtime/skill_runner.h"

namespace mlps_hps {

HpsNodeConfig readHpsNodeConfig(const mlps_sim::ConfigReader& r) {
  HpsNodeConfig c;
  r.get("artifact", c.artifact);
  if (c.artifact.empty())
    r.fail("artifact", "''", "an HPS artifact directory (hps_train's <out>/artifact)");
  r.get("state", c.state);
  r.get("sim", c.sim);
  r.get("action_ns", c.action_ns);
  r.get("list_skills", c.list_skills);
  r.get("max_decisions", c.max_decisions, 1, 1000000);
  r.get("explore", c.explore);
  unsigned long seed = c.seed;
  r.get("seed", seed);
  c.seed = seed;
  r.get("startup_timeout", c.startup_timeout, 0.1, 3600.0);
  r.get("server_timeout", c.server_timeout, 0.1, 3600.0);
  r.get("skill_timeout", c.skill_timeout, 0.01, 86400.0);
  r.get("cancel_timeout", c.cancel_timeout, 0.01, 3600.0);
  r.get("diagnostics_period", c.diagnostics_period, 0.0, 3600.0);
  r.get("subtask_entries", c.subtask_entries);
  r.get("record", c.record);
  r.get("solve_on_start", c.solve_on_start);
  r.get("frame_id", c.frame_id);
  r.get("marker_scale", c.marker_scale, 1e-3, 1e3);
  r.rejectUnknownKeys();
  return c;
}

namespace {
std::vector<int> indicesOrRefuse(const mlps_sim::ObsLayout& layout,
                                 const std::vector<std::string>& names) {
  try {
    return layout.indices(names);
  } catch (const std::invalid_argument& e) {
    throw ArtifactError("HPS artifact does not match the observation: its state layout [" +
                        mlps_sim::joinStrings(names) +
                        "] needs an entry the simulator does not publish: " + e.what());
  }
}
}  // namespace

HighLevelPolicy::HighLevelPolicy(const std::string& artifact_dir,
                                 const std::vector<std::string>& expected_state,
                                 const std::vector<mlps_skills::SkillInfo>& served,
                                 const mlps_sim::ObsLayout& layout, std::uint64_t seed)
    : meta_(readArtifactMeta(artifact_dir)), layout_(layout) {
  const std::vector<std::string>& state = expected_state.empty() ? meta_.state : expected_state;
  if (state != meta_.state)
    checkArtifact(meta_, state, meta_.state_dim, served);  // throws: names both
  // The dim of the state as this simulator lays it out goes into the check below, so a layout
  // whose entries have other sizes than at training time is refused too.
  for (const std::string& name : state) {
    if (name == kDecisionsStateEntry) {
      state_idx_.push_back(-1);
    } else {
      for (int i : indicesOrRefuse(layout_, {name})) state_idx_.push_back(i);
    }
  }
  AgentContext ctx;
  ctx.state_dim = static_cast<int>(state_idx_.size());
  ctx.skills = served;
  ctx.seed = seed;
  agent_ = loadArtifact(artifact_dir, state, ctx);
}

std::vector<double> HighLevelPolicy::state(const std::vector<double>& obs, int decisions) const {
  if (static_cast<int>(obs.size()) != layout_.size()) {
    throw std::invalid_argument("observation has " + std::to_string(obs.size()) +
                                " entries; its layout has " + std::to_string(layout_.size()));
  }
  std::vector<double> s(state_idx_.size());
  for (std::size_t i = 0; i < state_idx_.size(); ++i)
    s[i] = state_idx_[i] < 0 ? static_cast<double>(decisions) : obs[state_idx_[i]];
  return s;
}

void HighLevelPolicy::watchSubtasks(const std::vector<std::string>& entries) {
  std::vector<std::string> present;
  for (const auto& e : entries)
    if (layout_.has(e)) present.push_back(e);
  subtask_idx_ = layout_.indices(present);
}

std::vector<double> HighLevelPolicy::subtaskSignature(const std::vector<double>& obs) const {
  std::vector<double> v;
  for (int i : subtask_idx_)
    if (i < static_cast<int>(obs.size())) v.push_back(obs[i]);
  return v;
}

PlannedCall HighLevelPolicy::decide(const std::vector<double>& state, bool explore) {
  const Decision d = agent_->act(state, explore);
  PlannedCall c;
  c.k = d.k;
  const auto& info = meta_.skills.at(d.k);
  c.skill = info.name;
  c.z_unit = d.z;
  c.z = mapZ(info, d.z);  // the TPAMDP's mapping: the same z as in training
  c.stored = d.stored;
  c.q = d.q;
  return c;
}

const char* outcomeName(int outcome) {
  using mlps_skills::SkillOutcome;
  if (outcome == CallResult::kNoResult) return "NO_RESULT";
  if (outcome < static_cast<int>(SkillOutcome::Unknown) ||
      outcome > static_cast<int>(SkillOutcome::Aborted))
    return "UNKNOWN";
  return mlps_skills::toString(static_cast<SkillOutcome>(outcome));
}

HighLevelTransition SolveEpisode::record(const PlannedCall& call, const std::vector<double>& state,
                                         const CallResult& res,
                                         const std::vector<double>& next_state) {
  if (finished_)
    throw std::logic_error("SolveEpisode::record after the episode finished (" + reason_ + ")");
  HighLevelTransition t;
  t.state = state;
  t.k = call.k;
  t.stored = call.stored;
  t.reward = res.reward;
  t.next_state = next_state;
  ++decisions_;
  low_steps_ += res.low_steps;
  return_ += res.reward;
  // Only the simulator ends an episode; a failed or unanswered call is that step's outcome.
  t.done = res.have_obs && res.done;
  t.success = t.done && res.success;
  t.reason = t.done ? res.reason : "";
  t.terminal = t.done && res.reason != "timeout";  // the env's horizon is a cut, as in Tpamdp
  if (!t.done && max_decisions_ > 0 && decisions_ >= max_decisions_) {
    t.done = true;
    t.reason = "decisions";
  }
  if (t.done) {
    finished_ = true;
    success_ = t.success;
    reason_ = t.reason.empty() ? "done" : t.reason;
  }
  return t;
}

void SolveEpisode::abort(const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  reason_ = reason;
}

}  // namespace mlps_hps
