// libhamilton against MuJoCo on the same scenes, in one run (target
// mujoco_peer, CMake option HAMILTON_BENCH_MUJOCO; docs/performance.md,
// "MuJoCo as a peer"). For every scene the MJCF is written from the loaded
// libhamilton model (mjcf_from_model.hpp) and MuJoCo's compiled model is
// checked against it (mujoco_scene.hpp). Then:
//
//   accuracy  both engines over the run (the model's duration unless
//             --duration): energy drift max |E(t) - E(0)| / E_s, the loops'
//             opening, and the centres of mass at t = 1 s against each other
//             and against each engine's own dt/2 run (its error estimate),
//             so that a disagreement of the two engines shows as one;
//   timing    CPU time per step (this thread's clock), libhamilton's endpoint
//             step (augmented, default options, as bench_step's BM_Endpoint;
//             reduced with Newton's matrix dense and along the tree, no
//             multipliers recovered) against MuJoCo RK4 and semi-implicit
//             Euler (energy computation off), interleaved in rounds whose
//             order alternates; medians of the rounds and the median of the
//             per-round ratios (the reduced step along the tree against
//             MuJoCo).
//
// Prints two markdown tables (stdout) and progress (stderr).

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/load_model.hpp"
#include "mujoco_scene.hpp"
#include "support/bilateral_model.hpp"

namespace {

using hamilton::Model;
using hamilton::Vector3;
using hamilton::bench::MjcfOptions;
using hamilton::bench::MujocoScene;

struct SceneSpec {
  std::string label;
  std::string file;                  // under the models directory, or as given (--model)
  double loop_time_constant = 0.02;  // s, MuJoCo's solref of the loop closures and couplers
  bool as_given = false;             // file is a path of its own
  bool limits_off = false;           // the joint limits switched off (bilateral_model.hpp)
  double equality_impedance = 0.0;   // MuJoCo's solimp of the equalities; <= 0: its default
};

// The four-bar twice: MuJoCo's default loop stiffness and the stiffest it
// accepts at dt = 1 ms (a time constant of two steps).
const SceneSpec kScenes[] = {
    {"S1 pendulum", "S1_pendulum.yaml", 0.02},
    {"S2 double pendulum", "S2_double_pendulum.yaml", 0.02},
    {"S4 four-bar, MuJoCo solref 0.02 (default)", "S4_fourbar.yaml", 0.02},
    {"S4 four-bar, MuJoCo solref 0.002 (2 dt)", "S4_fourbar.yaml", 0.002},
    {"10-rod chain", "S3_chain_N10.yaml", 0.02},
    {"200-rod chain", "S3_chain_N200.yaml", 0.02},
    {"UR5 (URDF)", "urdf/ur5_robot.urdf", 0.02},
    // Ready pose, joint dampers, limits off (MuJoCo's are soft, ours dead
    // stops); the fingers' coupler (URDF mimic) a MuJoCo joint equality, the
    // stiffest it accepts (2 dt, solimp 0.9999).
    {"Panda (URDF, dampers, limits off)", "panda_dampers.yaml", 0.002, false, true, 0.9999},
};

struct Options {
  std::string models = HAMILTON_MODELS_DIR;
  std::string only;                // comma-separated substrings of the labels; empty: all
  std::vector<std::string> files;  // --model: these instead of the scenes
  double duration = 0.0;           // s; <= 0: the model's
  double compare_at = 1.0;         // s
  int rounds = 7;
  double batch_seconds = 0.1;
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// --- the two engines behind one small interface --------------------------

// libhamilton's endpoint step: augmented with default options (bench_step's
// BM_Endpoint), or reduced (dense or along the tree, no multipliers).
enum class Formulation { Augmented, ReducedDense, ReducedTree };

std::unique_ptr<hamilton::Scheme> make_step(const Model& model, Formulation f) {
  if (f == Formulation::Augmented)
    return std::make_unique<hamilton::HamiltonScheme>(model.system, hamilton::HamiltonOptions{});
  hamilton::ReducedOptions o;
  o.recover_multipliers = false;
  o.recursive = f == Formulation::ReducedTree;
  o.recursive_minimum = 0;
  return std::make_unique<hamilton::ReducedScheme>(model.system, o);
}

class HamiltonRun {
 public:
  HamiltonRun(const Model& model, double h, Formulation f = Formulation::Augmented)
      : model_(model), scheme_(make_step(model, f)), h_(h) {
    restart();
  }
  void restart() { scheme_->initialize(model_.initial.state); }
  void step() {
    const hamilton::StepReport r = scheme_->advance(h_);
    if (!r.ok()) throw std::runtime_error(model_.source + ": libhamilton step failed: " + r.reason);
  }
  double time() const { return scheme_->state().t; }
  double energy() const {
    const hamilton::State& s = scheme_->state();
    return model_.system.energy(s.q, s.v);
  }
  Vector3 com(const hamilton::Body& b) const { return scheme_->state().q.segment(b.offset(), 3); }
  double loop_opening(const std::vector<hamilton::bench::LoopClosure>& loops) const {
    double worst = 0.0;
    for (const auto& c : loops) {
      const auto X_A = pose_of(c.body_A), X_B = pose_of(c.body_B);
      worst = std::max(worst, (X_A.p_WBo + X_A.R_WB * c.p_A - X_B.p_WBo - X_B.R_WB * c.p_B).norm());
    }
    return worst;
  }

 private:
  hamilton::Pose pose_of(const hamilton::Body* b) const {
    return b ? hamilton::bench::body_pose(*b, scheme_->state().q) : hamilton::Pose{};
  }
  const Model& model_;
  std::unique_ptr<hamilton::Scheme> scheme_;
  double h_;
};

class MujocoRun {
 public:
  MujocoRun(const Model& model, const MjcfOptions& o, double h) : scene_(model, o) {
    scene_.model()->opt.timestep = h;
  }
  MujocoScene& scene() { return scene_; }
  void restart() { scene_.reset(); }
  void step() { mj_step(scene_.model(), scene_.data()); }
  double time() const { return scene_.data()->time; }
  void set_energy(bool on) {
    int& flags = scene_.model()->opt.enableflags;
    flags = on ? (flags | mjENBL_ENERGY) : (flags & ~mjENBL_ENERGY);
  }
  Vector3 com(const hamilton::Body& b) {
    const mjtNum* x = scene_.data()->xipos + 3 * scene_.body_id(b);
    return Vector3(x[0], x[1], x[2]);
  }

 private:
  MujocoScene scene_;
};

// --- accuracy ------------------------------------------------------------

struct Accuracy {
  double drift = 0.0;    // max |E - E0| / E_s over the run
  double opening = 0.0;  // m, max over the run
  std::vector<Vector3> com_at_compare;
};

double energy_scale(const Model& model, double E0) {
  return model.simulation.energy_scale > 0 ? model.simulation.energy_scale : std::abs(E0);
}

long step_count(double t, double h) { return std::lround(t / h); }

Accuracy measure(HamiltonRun& run, const Model& model, long steps, long compare_step,
                 const std::vector<hamilton::bench::LoopClosure>& loops) {
  Accuracy a;
  run.restart();
  const double E0 = run.energy(), Es = energy_scale(model, E0);
  for (long k = 1; k <= steps; ++k) {
    run.step();
    a.drift = std::max(a.drift, std::abs(run.energy() - E0) / Es);
    a.opening = std::max(a.opening, run.loop_opening(loops));
    if (k == compare_step)
      for (const auto& b : model.system.bodies()) a.com_at_compare.push_back(run.com(*b));
  }
  return a;
}

Accuracy measure(MujocoRun& run, const Model& model, long steps, long compare_step) {
  Accuracy a;
  run.set_energy(true);
  run.restart();
  const double E0 = run.scene().energy(), Es = energy_scale(model, E0);
  for (long k = 1; k <= steps; ++k) {
    run.step();
    // mj_forward at the new state: its energy and kinematics (mj_step's own
    // are of the previous state or an RK4 stage); the warm start it uses is
    // the one the next step uses too, so the trajectory is unchanged.
    a.drift = std::max(a.drift, std::abs(run.scene().energy() - E0) / Es);
    a.opening = std::max(a.opening, run.scene().loop_opening());
    if (k == compare_step)
      for (const auto& b : model.system.bodies()) a.com_at_compare.push_back(run.com(*b));
  }
  run.set_energy(false);
  return a;
}

double max_distance(const std::vector<Vector3>& a, const std::vector<Vector3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

// --- timing --------------------------------------------------------------

template <class Run>
double seconds_per_step(Run& run, long steps, double t_end, double h) {
  const double t0 = cpu_seconds();
  for (long k = 0; k < steps; ++k) {
    if (run.time() + h > t_end + 1e-9 * h) run.restart();  // stay within the run (as bench_step)
    run.step();
  }
  return (cpu_seconds() - t0) / double(steps);
}

template <class Run>
long batch_size(Run& run, double seconds, double t_end, double h) {
  long n = 1;
  double per = 0.0;
  while ((per = seconds_per_step(run, n, t_end, h)) * double(n) < 0.02) n *= 2;
  return std::max(1L, long(seconds / per));
}

struct Row {
  std::string label;
  double hl_us = 0, rk4_us = 0, euler_us = 0, ratio_rk4 = 0, ratio_euler = 0;
  double dense_us = 0, tree_us = 0, tree_rk4 = 0, tree_euler = 0;  // the reduced step
  Accuracy hl, rk4, euler;
  double deviation = 0, hl_error = 0, rk4_error = 0;
  bool loops = false, same = false;  // same: the deviation is what the engines' errors allow
  bool soft = false;                 // MuJoCo holds some rows softly (loops, couplers)
  double duration = 0;
};

std::string sci(double x, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
  return buf;
}

std::string fixed(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string time_us(double us) {
  return us >= 1000 ? fixed(us / 1000, 2) + " ms" : fixed(us, us < 10 ? 2 : 1) + " us";
}

Row run_scene(const SceneSpec& spec, const Options& opt) {
  Row row;
  row.label = spec.label;
  const std::string file = spec.as_given ? spec.file : opt.models + "/" + spec.file;
  const Model model =
      spec.limits_off ? hamilton::bilateral_model(file) : hamilton::load_model(file);
  const double h = model.simulation.dt;
  const double T = opt.duration > 0 ? opt.duration : model.simulation.duration;
  row.duration = T;
  const long steps = step_count(T, h);
  const double t_cmp = std::min(opt.compare_at, T);
  const long cmp = step_count(t_cmp, h);

  MjcfOptions rk4_options;
  rk4_options.loop_time_constant = spec.loop_time_constant;
  rk4_options.equality_impedance = spec.equality_impedance;
  MjcfOptions euler_options = rk4_options;
  euler_options.integrator = "Euler";

  HamiltonRun hl(model, h);
  MujocoRun rk4(model, rk4_options, h), euler(model, euler_options, h);
  rk4.scene().check_same_parameters(model, 1e-9);
  euler.scene().check_same_parameters(model, 1e-9);
  row.loops = !rk4.scene().mjcf().closures.empty();
  row.soft = row.loops || rk4.scene().mjcf().joint_equalities > 0;

  std::cerr << spec.label << ": accuracy over " << T << " s ..." << std::endl;
  const auto& loops = rk4.scene().mjcf().closures;
  row.hl = measure(hl, model, steps, cmp, loops);
  row.rk4 = measure(rk4, model, steps, cmp);
  row.euler = measure(euler, model, steps, cmp);
  {  // each engine's own error at t_cmp, from a run at dt/2
    HamiltonRun hl2(model, h / 2);
    MujocoRun rk42(model, rk4_options, h / 2);
    const Accuracy a = measure(hl2, model, 2 * cmp, 2 * cmp, loops);
    const Accuracy b = measure(rk42, model, 2 * cmp, 2 * cmp);
    row.hl_error = 4.0 / 3.0 * max_distance(row.hl.com_at_compare, a.com_at_compare);  // order 2
    row.rk4_error =
        16.0 / 15.0 * max_distance(row.rk4.com_at_compare, b.com_at_compare);  // order 4
  }
  row.deviation = max_distance(row.hl.com_at_compare, row.rk4.com_at_compare);
  row.same = row.deviation <= 3.0 * (row.hl_error + row.rk4_error) + 1e-12;

  std::cerr << spec.label << ": timing, " << opt.rounds << " rounds ..." << std::endl;
  HamiltonRun dense(model, h, Formulation::ReducedDense), tree(model, h, Formulation::ReducedTree);
  hl.restart(), rk4.restart(), euler.restart();
  const long n_hl = batch_size(hl, opt.batch_seconds, T, h);
  const long n_dense = batch_size(dense, opt.batch_seconds, T, h);
  const long n_tree = batch_size(tree, opt.batch_seconds, T, h);
  const long n_rk4 = batch_size(rk4, opt.batch_seconds, T, h);
  const long n_euler = batch_size(euler, opt.batch_seconds, T, h);
  std::vector<double> t_hl, t_dense, t_tree, t_rk4, t_euler, r_rk4, r_euler, rt_rk4, rt_euler;
  for (int r = 0; r < opt.rounds; ++r) {
    double a, d, e, b, c;
    if (r % 2 == 0) {
      a = seconds_per_step(hl, n_hl, T, h);
      d = seconds_per_step(dense, n_dense, T, h);
      e = seconds_per_step(tree, n_tree, T, h);
      b = seconds_per_step(rk4, n_rk4, T, h);
      c = seconds_per_step(euler, n_euler, T, h);
    } else {
      c = seconds_per_step(euler, n_euler, T, h);
      b = seconds_per_step(rk4, n_rk4, T, h);
      e = seconds_per_step(tree, n_tree, T, h);
      d = seconds_per_step(dense, n_dense, T, h);
      a = seconds_per_step(hl, n_hl, T, h);
    }
    t_hl.push_back(a), t_dense.push_back(d), t_tree.push_back(e), t_rk4.push_back(b),
        t_euler.push_back(c);
    r_rk4.push_back(a / b), r_euler.push_back(a / c);
    rt_rk4.push_back(std::min(d, e) / b), rt_euler.push_back(std::min(d, e) / c);
  }
  row.hl_us = 1e6 * median(t_hl);
  row.dense_us = 1e6 * median(t_dense);
  row.tree_us = 1e6 * median(t_tree);
  row.rk4_us = 1e6 * median(t_rk4);
  row.euler_us = 1e6 * median(t_euler);
  row.ratio_rk4 = median(r_rk4);
  row.ratio_euler = median(r_euler);
  row.tree_rk4 = median(rt_rk4);
  row.tree_euler = median(rt_euler);
  return row;
}

// Two tables with one row per scene: time per step, then what each engine's
// motion is worth.
void print_tables(const std::vector<Row>& rows) {
  std::cout << "| scene | libhamilton augmented | reduced, dense | reduced, along the tree "
               "| MuJoCo RK4 | augmented / RK4 | faster reduced / RK4 | MuJoCo Euler "
               "| augmented / Euler | faster reduced / Euler |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Row& r : rows)
    std::cout << "| " << r.label << " | " << time_us(r.hl_us) << " | " << time_us(r.dense_us)
              << " | " << time_us(r.tree_us) << " | " << time_us(r.rk4_us) << " | "
              << fixed(r.ratio_rk4, 2) << " | " << fixed(r.tree_rk4, 2) << " | "
              << time_us(r.euler_us) << " | " << fixed(r.ratio_euler, 2) << " | "
              << fixed(r.tree_euler, 2) << " |\n";
  std::cout << "\n| scene | run | energy drift: libhamilton / RK4 / Euler "
               "| loop opening (m): libhamilton / RK4 / Euler "
               "| centres of mass at the comparison time, libhamilton - RK4 (m) "
               "| own error estimates: libhamilton / RK4 (m) |\n"
            << "| --- | --- | --- | --- | --- | --- |\n";
  for (const Row& r : rows) {
    std::cout << "| " << r.label << " | " << r.duration << " s | " << sci(r.hl.drift) << " / "
              << sci(r.rk4.drift) << " / " << sci(r.euler.drift) << " | ";
    if (r.loops)
      std::cout << sci(r.hl.opening) << " / " << sci(r.rk4.opening) << " / "
                << sci(r.euler.opening);
    else
      std::cout << "(no loop)";
    // With a loop, MuJoCo's soft closure moves the mechanism off libhamilton's
    // by up to its opening: a model difference, not an integration error.
    const char* verdict = r.same    ? ""
                          : r.loops ? " (MuJoCo's loop is soft)"
                          : r.soft  ? " (MuJoCo's coupler is soft)"
                                    : " (DIFFER)";
    std::cout << " | " << sci(r.deviation) << verdict << " | " << sci(r.hl_error) << " / "
              << sci(r.rk4_error) << " |\n";
  }
}

void usage() {
  std::cout << "usage: mujoco_peer [--scenes A,B] [--model FILE]... [--duration S] "
               "[--compare-at S] [--rounds N] [--batch-seconds S] [--models DIR]\n"
               "  libhamilton's endpoint step against MuJoCo RK4 and Euler on the same scenes,\n"
               "  one run, interleaved (docs/performance.md). Scenes:";
  for (const SceneSpec& s : kScenes) std::cout << "\n    " << s.label << "  (" << s.file << ")";
  std::cout << "\n  --scenes     substrings of the labels or file names (default: all)\n"
               "  --model      a model file of your own instead of the scenes (repeatable)\n"
               "  --duration   s, the accuracy run and the timing's restart period "
               "(default: the model's)\n"
               "  --compare-at s, when the centres of mass are compared (default 1, or the run's "
               "end)\n"
               "  --rounds     interleaved timing rounds (default 7)\n"
               "  --batch-seconds  CPU seconds per engine per round (default 0.1)\n"
               "Exit status 1 when the two engines' models or motions differ.\n";
}

bool selected(const SceneSpec& s, const std::string& only) {
  if (only.empty()) return true;
  std::stringstream list(only);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty() &&
        (s.label.find(item) != std::string::npos || s.file.find(item) != std::string::npos))
      return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // MuJoCo prints its warnings (e.g. an unstable simulation) on stdout; keep
  // them off the table.
  mju_user_warning = [](const char* message) { std::cerr << "MuJoCo: " << message << "\n"; };
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "mujoco_peer: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--help" || a == "-h") {
        usage();
        return 0;
      } else if (a == "--scenes") {
        opt.only = value();
      } else if (a == "--duration") {
        opt.duration = std::stod(value());
      } else if (a == "--compare-at") {
        opt.compare_at = std::stod(value());
      } else if (a == "--rounds") {
        opt.rounds = std::max(1, std::stoi(value()));
      } else if (a == "--batch-seconds") {
        opt.batch_seconds = std::stod(value());
      } else if (a == "--model") {
        opt.files.push_back(value());
      } else if (a == "--models") {
        opt.models = value();
      } else {
        std::cerr << "mujoco_peer: unknown argument '" << a << "' (see --help)\n";
        return 2;
      }
    } catch (const std::logic_error&) {
      std::cerr << "mujoco_peer: " << a << ": not a number\n";
      return 2;
    }
  }
  std::vector<Row> rows;
  const std::string load_before = load_average();
  try {
    for (const std::string& f : opt.files) rows.push_back(run_scene({f, f, 0.02, true}, opt));
    if (opt.files.empty())
      for (const SceneSpec& s : kScenes)
        if (selected(s, opt.only)) rows.push_back(run_scene(s, opt));
  } catch (const std::exception& e) {
    std::cerr << "mujoco_peer: " << e.what() << "\n";
    return 1;
  }
  std::cout << "MuJoCo " << mj_versionString()
            << ", the models' dt (1 ms in all the scenes), CPU time per step, medians of "
            << opt.rounds << " interleaved rounds; load average before: " << load_before
            << ", after: " << load_average() << "; positions compared at t = " << opt.compare_at
            << " s or the run's end\n\n";
  print_tables(rows);
  bool same = true;
  for (const Row& r : rows) same = same && (r.same || r.soft);
  if (!same) std::cerr << "mujoco_peer: the engines' motions differ (see the table)\n";
  return same ? 0 : 1;
}
