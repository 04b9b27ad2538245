#include "mlps_hps/episode_trace.h"

#include <cctype>
#include <cstdlib>
#include <iomanip>

namespace mlps_hps {

namespace {

// Removes the observer however the episode ends (an agent or env exception included).
class ObserverGuard {
 public:
  ObserverGuard(Tpamdp& tp, Tpamdp::StepObserver f) : tp_(tp) { tp_.setStepObserver(std::move(f)); }
  ~ObserverGuard() { tp_.setStepObserver(nullptr); }
  ObserverGuard(const ObserverGuard&) = delete;
  ObserverGuard& operator=(const ObserverGuard&) = delete;

 private:
  Tpamdp& tp_;
};

// Barrier index from a corridor primitive's "b<i>_" prefix; -1 for course-wide primitives.
int barrierOf(const std::string& name) {
  if (name.size() < 3 || name[0] != 'b' || !std::isdigit(static_cast<unsigned char>(name[1]))) {
    return -1;
  }
  std::size_t i = 1;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i >= name.size() || name[i] != '_') return -1;
  return std::atoi(name.substr(1, i - 1).c_str());
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

EpisodeTrace traceEpisode(Tpamdp& tp, PamdpAgent& agent, const mlps_sim::TaskParams& task,
                          std::uint64_t seed, bool explore) {
  EpisodeTrace trace;
  std::vector<double> s = tp.reset(task, seed);
  const mlps_sim::Env& env = tp.env();
  const Eigen::Vector3d start = env.robot().basePosition(env.data());
  trace.start_x = start.x();
  trace.start_y = start.y();
  int completed = 0;  // subtasks completed before the current step
  ObserverGuard guard(tp, [&](int k, const std::vector<double>& z, const mlps_sim::StepResult& r) {
    TraceRow row;
    row.step = static_cast<int>(trace.rows.size());
    row.decision = tp.decisions();  // not yet incremented for the running call
    row.k = k;
    row.skill = tp.skills().info(k).name;
    row.z = z;
    row.barrier = completed;
    const Eigen::Vector3d p = env.robot().basePosition(env.data());
    row.x = p.x();
    row.y = p.y();
    row.reward = r.reward;
    trace.rows.push_back(std::move(row));
    completed = r.subtasks_completed;
  });
  while (!tp.done()) {
    std::vector<SkillValue> values = agent.skillValues(s);  // before act: it draws nothing
    Decision d = agent.act(s, explore);
    HighLevelStep h = tp.step(d.k, d.z);
    trace.ret += h.reward;
    trace.success = h.success;
    trace.reason = h.reason;
    s = h.state;
    trace.calls.push_back({d.k, std::move(h), std::move(values)});
  }
  return trace;
}

void writeTraceCsv(std::ostream& out, const EpisodeTrace& trace, int z_width) {
  out << "step,decision,k,skill";
  for (int i = 0; i < z_width; ++i) out << ",z" << i;
  out << ",barrier,x,y,reward\n";
  out << std::setprecision(8);
  for (const auto& r : trace.rows) {
    out << r.step << ',' << r.decision << ',' << r.k << ',' << r.skill;
    for (int i = 0; i < z_width; ++i) {
      out << ',';
      if (i < static_cast<int>(r.z.size())) out << r.z[i];
    }
    out << ',' << r.barrier << ',' << r.x << ',' << r.y << ',' << r.reward << '\n';
  }
}

std::vector<GeometryRow> sceneGeometry(const mlps_sim::Env& env) {
  std::vector<GeometryRow> rows;
  for (const auto& p : env.scene().primitives) {
    GeometryRow g;
    g.kind = mlps_sim::toString(p.kind);
    // Catch floors sit far below the deck: they mark where the robot falls.
    if (p.kind == mlps_sim::PrimitiveKind::Floor && endsWith(p.name, "pit")) g.kind = "chasm";
    if (p.kind == mlps_sim::PrimitiveKind::Floor && endsWith(p.name, "gap_bottom")) g.kind = "gap";
    g.barrier = barrierOf(p.name);
    const double hx = p.size.x();
    const double hy = p.shape == mlps_sim::Shape::Box ? p.size.y() : p.size.x();
    g.x0 = p.pos.x() - hx;
    g.x1 = p.pos.x() + hx;
    g.y0 = p.pos.y() - hy;
    g.y1 = p.pos.y() + hy;
    g.name = p.name;
    rows.push_back(std::move(g));
  }
  const std::vector<mlps_sim::SubtaskSegment> segments = env.task().subtaskSegments();
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    GeometryRow g;
    g.kind = "segment";
    g.barrier = i;
    g.y0 = segments[i].y0;
    g.y1 = segments[i].y1;
    g.name = segments[i].family;
    rows.push_back(std::move(g));
  }
  const Eigen::Vector3d start = env.task().robotStart();  // before reset noise
  rows.push_back({"start", -1, start.x(), start.y(), start.x(), start.y(), "start"});
  return rows;
}

void writeGeometryCsv(std::ostream& out, const std::vector<GeometryRow>& rows) {
  out << "kind,barrier,x0,y0,x1,y1,name\n" << std::setprecision(8);
  for (const auto& g : rows) {
    out << g.kind << ',' << g.barrier << ',' << g.x0 << ',' << g.y0 << ',' << g.x1 << ',' << g.y1
        << ',' << g.name << '\n';
  }
}

}  // namespace mlps_hps
