// One episode of a PAMDP policy traced at the low level (one row per primitive step, with the
// call that produced it), and the task's layout as flat rectangles: what hps_trace writes and
// scripts/plot_course.py draws as a top-down picture of the course.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "mlps_hps/agent.h"
#include "mlps_hps/tpamdp.h"

namespace mlps_hps {

struct TraceRow {
  int step = 0;      // low-level step in the episode, from 0
  int decision = 0;  // index of the high-level call that made this step, from 0
  int k = 0;
  std::string skill;
  std::vector<double> z;    // skill-space z of the call (after mapping into the bounds)
  int barrier = 0;          // subtasks completed before this step = the barrier being worked on
  double x = 0.0, y = 0.0;  // robot base, world frame, after the step
  double reward = 0.0;      // the env's reward of this step
};

struct TraceCall {
  int k = 0;
  HighLevelStep step;              // as Tpamdp::step returned it
  std::vector<SkillValue> values;  // the agent's view of every skill at the call's state
};

struct EpisodeTrace {
  std::vector<TraceRow> rows;
  std::vector<TraceCall> calls;         // one per decision
  double start_x = 0.0, start_y = 0.0;  // robot base after the reset
  double ret = 0.0;
  bool success = false;
  std::string reason;
};

// Runs one episode the way evaluate() does (reset(task, seed), then agent.act(s, explore) until
// done), recording every low-level step through Tpamdp's step observer (removed afterwards).
EpisodeTrace traceEpisode(Tpamdp& tp, PamdpAgent& agent, const mlps_sim::TaskParams& task,
                          std::uint64_t seed, bool explore = false);

// Header step,decision,k,skill,z0..z{z_width-1},barrier,x,y,reward; a call with fewer z dims
// leaves the rest empty.
void writeTraceCsv(std::ostream& out, const EpisodeTrace& trace, int z_width);

// One axis-aligned rectangle of the layout in the world's x-y plane (spheres: their bounding
// square). kind: the primitive kind (wall, door, bridge, coin, box, goal, floor), "chasm" / "gap"
// for the catch floors under a bridge's chasm / a box's gap, "segment" for a barrier's extent
// along the corridor (name = its family), "start" for the robot's start point.
struct GeometryRow {
  std::string kind;
  int barrier = -1;  // -1: shared by the whole course (side walls, pads, final goal)
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  std::string name;  // the scene primitive's name, or the barrier's family for a segment
};

// The layout of the env's current scene (call after a reset); segments only for corridor tasks.
std::vector<GeometryRow> sceneGeometry(const mlps_sim::Env& env);
// Header kind,barrier,x0,y0,x1,y1,name.
void writeGeometryCsv(std::ostream& out, const std::vector<GeometryRow>& rows);

}  // namespace mlps_hps
