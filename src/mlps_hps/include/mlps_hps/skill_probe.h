// Which parameters of one skill work from a given point of an episode? Replays a fixed prefix of
// high-level calls, then tries every z of a regular grid over the skill's unit box [-1, 1]^d,
// each from the same state (the episode is replayed from its reset for every grid point). The
// question HPS answers by search, asked exhaustively: it separates "the skill cannot do this
// barrier from here" from "HPS did not find the z" (what hps_probe prints).
#pragma once

#include <cstdint>
#include <vector>

#include "mlps_hps/tpamdp.h"

namespace mlps_hps {

struct ProbeCall {
  int k = 0;
  std::vector<double> z_unit;  // empty for a discrete skill
};

struct ProbePoint {
  std::vector<double> z_unit;  // the grid point
  HighLevelStep step;          // the probed call's outcome
  bool advanced = false;       // it completed at least one more barrier than the prefix had
};

struct ProbeResult {
  HighLevelStep after_prefix;  // the last prefix call (barriers, state); empty prefix: default
  int barriers_before = 0;
  std::vector<ProbePoint> points;
  int advanced = 0;  // grid points that passed a barrier
};

// Throws std::invalid_argument for a bad k (prefix or probed), a prefix z of the wrong length,
// per_dim < 1, or a prefix that ends the episode.
ProbeResult probeSkill(Tpamdp& tp, const mlps_sim::TaskParams& task, std::uint64_t seed,
                       const std::vector<ProbeCall>& prefix, int k, int per_dim);

}  // namespace mlps_hps
