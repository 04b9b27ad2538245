// A coffee task = a sequence of subtasks (push, pull, button, reach, return) in the coffee
// scene. A single family is one subtask scored densely (MetaWorld v2 rewards); make_coffee and
// coffee_smooth chain several with a sparse bonus per completed subtask, as the course does for
// barriers.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mlps_sim/families/coffee_scene.h"

namespace mlps_sim {

class CoffeeSubtask {
 public:
  virtual ~CoffeeSubtask() = default;
  virtual std::string kind() const = 0;  // push, pull, button, reach, return
  // The subtask starts (episode start or after the previous subtask): record initial distances.
  virtual void begin(const CoffeeState& s) = 0;
  // Dense reward of this step; sets `success` once the subtask's threshold is met.
  virtual double step(const CoffeeState& s, bool& success) = 0;
  virtual std::optional<Eigen::Vector3d> goal() const { return std::nullopt; }
};

// push / pull (MetaWorld coffee-push-v2 / coffee-pull-v2): hamacher(caging, in_place),
// + 1 + 5 in_place with the hand within 0.04 of the mug and the gripper open, = 10 once the
// scaled distance |(mug - goal) * (2, 2, 1)| < 0.05; success: |mug - goal| <= mug_success.
class MugToGoal : public CoffeeSubtask {
 public:
  MugToGoal(std::string kind, const Eigen::Vector3d& goal, const CoffeeSceneConfig& cfg);
  std::string kind() const override { return kind_; }
  void begin(const CoffeeState& s) override;
  double step(const CoffeeState& s, bool& success) override;
  std::optional<Eigen::Vector3d> goal() const override { return goal_; }
  static double scaledDistance(const Eigen::Vector3d& mug, const Eigen::Vector3d& goal);

 private:
  std::string kind_;
  Eigen::Vector3d goal_;
  CoffeeSceneConfig cfg_;
  Eigen::Vector3d mug_init_, hand_init_;
};

// button (MetaWorld coffee-button-v2): 2 hamacher(closed, near_button), + 8 pressed when the
// hand is within 0.05 of the button tip; success: travel >= press_threshold, and with `mug_at`
// the mug within mug_success of it too (make_coffee: the mug under the spout, so a press
// beside an empty spout is no coffee). (MetaWorld feeds its obs[3], the opening, into
// "tcp_closed"; we use what the name says, 1 - opening.)
class PressButton : public CoffeeSubtask {
 public:
  explicit PressButton(const CoffeeSceneConfig& cfg,
                       std::optional<Eigen::Vector3d> mug_at = std::nullopt)
      : cfg_(cfg), mug_at_(std::move(mug_at)) {}
  std::string kind() const override { return "button"; }
  void begin(const CoffeeState& s) override;
  double step(const CoffeeState& s, bool& success) override;

 private:
  CoffeeSceneConfig cfg_;
  std::optional<Eigen::Vector3d> mug_at_;
  Eigen::Vector3d rest_, hand_init_;
};

// reach (target: the mug) / return (target: hand_home), as MetaWorld reach-v2:
// 10 tolerance(d, (0, hand_success), initial d); success: d <= hand_success.
class HandToTarget : public CoffeeSubtask {
 public:
  HandToTarget(std::string kind, const CoffeeSceneConfig& cfg);
  std::string kind() const override { return kind_; }
  void begin(const CoffeeState& s) override;
  double step(const CoffeeState& s, bool& success) override;

 private:
  Eigen::Vector3d target(const CoffeeState& s) const;
  std::string kind_;
  CoffeeSceneConfig cfg_;
  double init_dist_ = 0.0;
};

// Builds a subtask by kind; `goal` is used by push and pull only.
std::unique_ptr<CoffeeSubtask> makeCoffeeSubtask(const std::string& kind,
                                                 const Eigen::Vector3d& goal,
                                                 const CoffeeSceneConfig& cfg);

enum class CoffeeReward { Dense, Sparse, DenseAndSparse };
CoffeeReward readCoffeeReward(const ConfigReader& r, CoffeeReward def);

enum class HandStart { Home, AboveMug, RandomBox };

// A start with the hand holding the mug (button and return, chained after a push or pull).
struct HoldMugStart {
  // Fraction of resets that start with the hand holding the mug where it stands (fingers closed
  // on it, as a push or pull leaves it), so a skill chained after those learns to let go.
  // 0: never (no random draw, resets as before).
  double fraction = 0.0;
  // Then the hand lifts the held mug by a height drawn uniformly from [lift[0], lift[1]] (m):
  // the learned push ends with the mug carried off the table. [0, 0]: no lift, no draw.
  Eigen::Vector2d lift = Eigen::Vector2d::Zero();
};
// Reads hold_mug_fraction and hold_mug_lift.
HoldMugStart readHoldMugStart(const ConfigReader& r);

// A start with the hand just above the mug, fingers open, where a reach leaves it (a pull
// chained after a reach in make-coffee; the family's own start is higher, above_mug).
struct NearMugStart {
  // Fraction of resets that start so; 0: never (no random draw, resets as before).
  double fraction = 0.0;
  // The hand above the mug centre by a height drawn from [height[0], height[1]] (m), offset in x
  // and y each by U(-offset, offset): the learned reach ends 3.3-4.8 cm above the mug, within
  // 2.6 cm of its axis (coffee_pull_chain.yaml).
  Eigen::Vector2d height{0.033, 0.048};
  double offset = 0.025;
};
// Reads near_mug_fraction, near_mug_height and near_mug_offset.
NearMugStart readNearMugStart(const ConfigReader& r);

struct CoffeeTaskSpec {
  std::string family;
  CoffeeSceneConfig scene;
  CoffeeGeometry geometry;
  // Mug start, drawn at each reset: uniform in mug_x x mug_y (a zero-width range fixes it),
  // redrawn until at least min_separation (in x, y) from keep_away when that is set.
  Eigen::Vector2d mug_x{0.0, 0.0}, mug_y{0.6, 0.6};
  std::optional<Eigen::Vector2d> keep_away;
  double min_separation = 0.0;
  HandStart hand_start = HandStart::Home;
  Eigen::Vector3d hand_low = Eigen::Vector3d::Zero(), hand_high = Eigen::Vector3d::Zero();
  HoldMugStart hold_mug;
  NearMugStart near_mug;
  // Observation entries beyond hand, grip, mug, mug_quat.
  bool observe_goal = false;    // `goal` (3): the current subtask's goal (zeros if none)
  bool observe_button = false;  // `button` (3): the button tip position
  std::vector<std::string> subtask_labels;  // `subtask`: one-hot of the current kind
  bool observe_progress = false;            // `subtasks_done` (1)
  CoffeeReward reward = CoffeeReward::Dense;
  double subtask_bonus = 5.0;
  double final_bonus = 100.0;
  // Single-subtask tasks only. false (the default) runs to the horizon as MetaWorld does,
  // reporting success on every step the threshold holds, so staying solved keeps paying the
  // 10-point "at the goal" reward. true ends the episode at success, which forfeits the dense
  // reward of the remaining steps: loitering next to the solution then outscores solving
  // (test CoffeeRewards.*).
  bool end_on_success = false;
  // > 0: a mug tilted more than this many degrees from upright ends the episode without
  // success (reason "mug_tipped"): a knocked-over mug has spilled, and coffee poured into it is
  // no coffee. 0: unchecked (MetaWorld's single tasks do not check it).
  double max_mug_tilt_deg = 0.0;
};

class CoffeeTask : public Task {
 public:
  CoffeeTask(CoffeeTaskSpec spec, std::vector<std::unique_ptr<CoffeeSubtask>> subtasks);

  void buildScene(Scene& scene) const override;
  ObsLayout observationLayout(const Robot& robot) const override;
  Eigen::Vector3d robotStart() const override { return spec_.scene.hand_home; }
  void bind(const mjModel* model) override;
  void reset(World& world, Rng& rng) override;
  TaskStep afterStep(World& world) override;
  void observe(const World& world, double* out) const override;
  int subtaskCount() const override { return static_cast<int>(subtasks_.size()); }

  int current() const { return current_; }
  const CoffeeSubtask& subtask(int i) const { return *subtasks_.at(i); }
  const CoffeeTaskSpec& spec() const { return spec_; }
  // The mug start of the current episode.
  const Eigen::Vector2d& mugStart() const { return mug_start_; }

 private:
  void graspMug(World& world, const GripperRobot& g, Rng& rng);  // the hold_mug start
  bool mugTipped(const CoffeeState& s) const;  // past spec_.max_mug_tilt_deg, if checked
  CoffeeTaskSpec spec_;
  std::vector<std::unique_ptr<CoffeeSubtask>> subtasks_;
  CoffeeBinding binding_;
  Eigen::Vector2d mug_start_ = Eigen::Vector2d::Zero();
  int current_ = 0;
  int completed_ = 0;
};

}  // namespace mlps_sim

namespace mlps_sim {

// Shared plumbing of the coffee families: name, horizon, scene config, hidden-parameter spec.
class CoffeeFamily : public TaskFamily {
 public:
  std::string name() const override { return name_; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  const CoffeeSceneConfig& scene() const { return scene_; }

 protected:
  // Reads `horizon`, `max_mug_tilt_deg` (default 0, unchecked, for single families; 45 for the
  // chained ones) and the `scene` section; single families also `end_on_success`.
  CoffeeFamily(std::string name, const ConfigReader& r, int default_horizon = 500,
               bool single = true);
  // The spec fields every coffee family sets the same way: family, scene and the two keys above.
  CoffeeTaskSpec baseSpec() const;
  std::string name_;
  int horizon_ = 500;
  bool end_on_success_ = false;
  double max_mug_tilt_deg_ = 0.0;
  CoffeeSceneConfig scene_;
  ParamSpec spec_;
};

}  // namespace mlps_sim
