#include "mlps_hps/doors_course.h"

namespace mlps_hps {

std::unique_ptr<mlps_sim::TaskFamily> DoorsFamily::create(const mlps_sim::ConfigReader& r) {
  auto f = std::make_unique<DoorsFamily>();
  f->corridor_ = mlps_sim::readCorridorConfig(r.child("corridor"));
  f->door_ = mlps_sim::readDoorwayConfig(r.child("doorway"));
  int n = 2;
  r.get("barriers", n, 1, 100);
  f->horizon_ = 400 * n;
  r.get("horizon", f->horizon_, 1, 10000000);
  std::string reward = "sparse";
  r.getChoice("reward", reward, {"sparse", "dense", "dense_and_sparse"});
  f->reward_ = reward == "sparse"  ? mlps_sim::CorridorReward::Sparse
               : reward == "dense" ? mlps_sim::CorridorReward::Dense
                                   : mlps_sim::CorridorReward::DenseAndSparse;
  r.get("per_barrier", f->rewards_.per_barrier, 0.0, 1e6);
  r.get("final_goal", f->rewards_.final_goal, 0.0, 1e6);
  std::vector<double> range{-10.0, 10.0};
  r.get("door_range", range);
  const double limit = f->corridor_.half_width - f->door_.door_width / 2;
  if (range.size() != 2 || range[0] > range[1] || range[0] < -limit || range[1] > limit) {
    r.fail("door_range", std::to_string(range.size()) + " entries",
           "[lo, hi] with lo <= hi inside +-" + std::to_string(limit));
  }
  r.rejectUnknownKeys();
  for (int i = 0; i < n; ++i) {
    f->spec_.names.push_back("door_x_" + std::to_string(i));
    f->spec_.lower.push_back(range[0]);
    f->spec_.upper.push_back(range[1]);
  }
  return f;
}

std::unique_ptr<mlps_sim::Task> DoorsFamily::makeTask(const mlps_sim::TaskParams& p) const {
  std::vector<std::unique_ptr<mlps_sim::Barrier>> b;
  for (double x : p) b.push_back(std::make_unique<mlps_sim::DoorwayBarrier>(x, door_, corridor_));
  return std::make_unique<mlps_sim::CorridorTask>(std::move(b), corridor_, reward_, rewards_);
}

}  // namespace mlps_hps
