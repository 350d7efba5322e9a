// multibody-sim: simulate a mechanism described in YAML by the direct
// solution of Hamilton's law, or compare it with ODE/DAE baselines.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "check_command.hpp"
#include "exit_codes.hpp"
#include "hamilton/logging.hpp"
#include "run_command.hpp"
#include "study_command.hpp"
#include "sweep_command.hpp"
#include "types_command.hpp"

namespace {

void add_overrides(CLI::App* cmd, msim::Overrides& o, bool with_scheme) {
  if (with_scheme)
    cmd->add_option("--scheme", o.scheme,
                    "endpoint (default: Hamilton's law, constraints at step ends), midpoint "
                    "(constraints at step midpoints, the paper's failing variant), implicit "
                    "(minimal coordinates, particle on a surface), cvode (ODE baseline), ida "
                    "(index-2 DAE baseline)");
  cmd->add_option("--duration", o.duration, "simulated time in s (default: the model's)");
  cmd->add_option("--energy-limit", o.energy_limit,
                  "stop as diverged once the relative energy balance |E - E0 + dissipated - "
                  "supplied| (|dE| for a conservative model) exceeds this (default 1 for "
                  "models without forces, off otherwise; 0 turns it off)");
  cmd->add_option("--cvode-method", o.cvode_method, "adams (default) or bdf");
  cmd->add_option(
         "--formulation", o.formulation,
         "endpoint step's unknowns: auto (reduced where it applies with a rigid body, up to "
         "12 bodies and above where it runs along the tree, measured, else augmented), augmented "
         "(every row with a multiplier, the "
         "reference) or reduced (a spanning tree's rows eliminated by the discrete "
         "null-space method, loop closures kept with multipliers; the same solution); "
         "default: the model's simulation.formulation, auto")
      ->check(CLI::IsMember({"augmented", "reduced", "auto"}));
  cmd->add_option("--ida-form", o.ida_form,
                  "index2 (default: velocity constraint, the paper's) or ggl (stabilised: "
                  "position and velocity constraints)");
  cmd->add_option("--rtol", o.rtol,
                  "relative tolerance of cvode/ida and of --adaptive (default 1e-8)");
  cmd->add_option("--atol", o.atol,
                  "absolute tolerance of cvode/ida (default 1e-10) and of --adaptive (default "
                  "rtol/100)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "multibody-sim: multibody dynamics by the direct solution of Hamilton's law, with\n"
      "constraints appended by Lagrange multipliers and enforced at the end of each step.\n"
      "Units are SI throughout (m, kg, s, J). Exit codes: 0 success, 2 bad input, 3 simulation\n"
      "failed (the summary says where), 4 output not writable, 1 internal error; 128 + N: run\n"
      "stopped by signal N (130 Ctrl-C, 143 SIGTERM) at a step boundary, outputs and summary "
      "written."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "multibody-sim " HAMILTON_VERSION);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  msim::RunArgs run;
  auto* run_cmd = app.add_subcommand(
      "run", "simulate a model; prints a summary, optionally writes the trajectory as CSV");
  run_cmd->add_option("MODEL", run.model, "model file (.yaml, or a robot as .urdf)")->required();
  add_overrides(run_cmd, run.overrides, true);
  run_cmd->add_option("--dt", run.overrides.dt,
                      "time step in s (cvode/ida: output interval; default: the model's)");
  run_cmd->add_option("--out", run.out,
                      "CSV trajectory, one row per step: t, coordinates, rates, E (J), dE, "
                      "constraint g and its rate");
  run_cmd->add_option("--summary-json", run.summary_json,
                      "JSON summary to FILE, or '-' for stdout");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no summary text, no progress bar");
  run_cmd->add_option("--reactions", run.reactions,
                      "CSV of joint reaction forces, one row per step: t, then per joint "
                      "Fx, Fy, Fz (N) and Tx, Ty, Tz (N m) in the joint frame");
  run_cmd->add_option("--joints", run.joints,
                      "CSV of the joints' own coordinates and rates, one row per step: t, "
                      "JOINT.angle ... (rad or m), then JOINT.angle_dot ... (per s)");
  run_cmd->add_option("--html", run.html,
                      "the run as ONE self-contained HTML page that plays it in 3-D (no network "
                      "needed): play/pause, time slider, speed, orbit camera, joint frames, "
                      "labels; |dE| and max |g| against time below");
  run_cmd->add_option("--poses", run.poses,
                      "CSV of body poses, one row per step: t, then per body BODY.x, .y, .z "
                      "(m, world, body frame origin) and BODY.qw, .qx, .qy, .qz (unit "
                      "quaternion, w >= 0): MuJoCo's free-joint qpos order");
  run_cmd
      ->add_option("--order", run.overrides.order,
                   "endpoint: order of the step, 2 (default; 4 with --adaptive), 4, 6 or 8 "
                   "(symmetric compositions of endpoint steps: energy and constraints stay "
                   "exact; docs/theory.md)")
      ->check(CLI::IsMember({2, 4, 6, 8}));
  run_cmd->add_flag("--adaptive", run.overrides.adaptive,
                    "endpoint: adaptive step size by step doubling with --rtol/--atol; --dt is "
                    "then the output interval");
  run_cmd->add_flag("--project-velocities", run.project_velocities,
                    "write the velocities projected M-orthogonally onto the velocity constraint "
                    "(G v = 0) to --out and --joints; the scheme's state and the summary's "
                    "metrics are untouched");
  run_cmd->add_flag("--step-reduction", run.step_reduction,
                    "halve a step whose Newton iteration fails and retry, growing back after "
                    "successes (as simulation.step_reduction in the model)");

  msim::StudyArgs study;
  auto* study_cmd = app.add_subcommand(
      "study",
      "what accuracy costs: every applicable scheme over step sizes (fixed-step schemes) or\n"
      "tolerances (CVODE/IDA), each run measured against a reference solution (Richardson\n"
      "extrapolation of the endpoint scheme) for trajectory, energy and constraint errors,\n"
      "Newton iterations and stepping time; writes study.csv, study_summary.txt and PNG plots\n"
      "(work-precision diagrams, errors vs dt with order lines; gnuplot)");
  study_cmd->add_option("MODEL", study.model, "model file (.yaml or .urdf)")->required();
  study_cmd
      ->add_option("--schemes", study.schemes,
                   "schemes to run, comma separated: endpoint, endpoint-o4, endpoint-o6, "
                   "endpoint-o8 (composed steps of order 4, 6, 8), endpoint-adaptive (order 4, "
                   "swept over rtol), the same on the reduced step (endpoint-reduced, "
                   "endpoint-o4-reduced, ..., endpoint-adaptive-reduced; by default where "
                   "--formulation auto would choose it), midpoint, implicit, cvode (Adams), "
                   "cvode-bdf, ida "
                   "(default: all that apply; a scheme that refuses the model is skipped with "
                   "its reason)")
      ->delimiter(',');
  study_cmd
      ->add_option("--dts", study.dts,
                   "step sizes in s, comma separated (default 0.05,0.02,0.01,0.005,"
                   "0.002,0.001,0.0005,0.0002)")
      ->delimiter(',');
  study_cmd
      ->add_option("--dt-range", study.dt_range,
                   "MAX,MIN: step sizes MAX, MAX/2, MAX/4, ... down to MIN (s), instead of --dts")
      ->delimiter(',')
      ->expected(2);
  study_cmd
      ->add_option("--rtols", study.rtols,
                   "CVODE/IDA relative tolerances to sweep, atol = rtol/100 (default "
                   "1e-4,1e-6,1e-8,1e-10)")
      ->delimiter(',');
  study_cmd->add_flag("--sundials-dts", study.sundials_dts,
                      "also run CVODE/IDA over the step sizes as output intervals, at the "
                      "model's tolerances (the paper's figures)");
  study_cmd->add_option("--sample-dt", study.sample_dt,
                        "interval of the common output times the trajectory error is measured "
                        "at, and CVODE/IDA's output interval in the tolerance sweep (default: "
                        "the smallest multiple of the largest dt that all step sizes divide)");
  study_cmd->add_option("--reference-dt", study.reference_dt,
                        "h of the reference: endpoint runs at h, h/2, h/4 (default: the smallest "
                        "step size)");
  study_cmd
      ->add_option("--reference-order", study.reference_order,
                   "order of the reference's endpoint runs and extrapolation: 4 (default) or 2")
      ->check(CLI::IsMember({2, 4}));
  study_cmd->add_option("--series-dt", study.time_series_dt,
                        "step size of the energy-vs-time plot (default: the step closest to "
                        "0.001 s)");
  study_cmd->add_option("--out-dir", study.out_dir, "output folder (default study-<model name>)");
  study_cmd
      ->add_option("--repeat", study.repeat,
                   "timing repetitions per run; the median is reported (default 1)")
      ->check(CLI::PositiveNumber);
  study_cmd->add_option("--repeat-limit", study.repeat_limit,
                        "runs whose stepping takes longer than this many seconds are timed once "
                        "(default 5)");
  study_cmd->add_flag("--quick", study.quick,
                      "for CI: step sizes 0.01, 0.005, 0.0025, 0.00125 s; rtol 1e-4, "
                      "1e-6, 1e-8");
  study_cmd
      ->add_option("--html", study.html_run,
                   "SCHEME,DT: that run also writes the 3-D player page OUT_DIR/SCHEME_dtDT.html "
                   "(as run --html), e.g. --html endpoint,0.001")
      ->delimiter(',')
      ->expected(2);
  bool no_plots = false;
  study_cmd->add_flag("--no-plots", no_plots, "write the tables only");
  add_overrides(study_cmd, study.overrides, false);

  std::string check_model;
  auto* check_cmd = app.add_subcommand(
      "check", "load a model and report its bodies, joints, coordinates and constraint rows");
  check_cmd->add_option("MODEL", check_model, "model file (.yaml, or a robot as .urdf)")
      ->required();

  std::string type_name;
  auto* types_cmd = app.add_subcommand(
      "types",
      "list the body, joint, effect and surface types a model file can name (type: ...), one "
      "per line with a one-line description; with NAME, that type's fields, units and defaults");
  types_cmd->add_option("NAME", type_name, "a type name, e.g. revolute");

  msim::SweepArgs sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep",
      "many runs of one model with parameters varied (a sweep file: the model, the parameters\n"
      "by their path in it as lists, ranges, grids or seeded random samples, what to record;\n"
      "docs/sweeps.md), one row per run in run-id order; on threads, or across processes and\n"
      "machines as `mpirun -n N multibody-sim sweep ...`");
  sweep_cmd->add_option("FILE", sweep.file, "sweep file (.yaml)")->required();
  sweep_cmd->add_option("--out", sweep.out, "results table (CSV), appended as runs finish")
      ->required();
  sweep_cmd->add_option("--threads", sweep.threads, "parallel runs (default: the cores; MPI: 1)")
      ->check(CLI::PositiveNumber);
  sweep_cmd->add_flag("--resume", sweep.resume,
                      "keep the rows already in --out and run only the missing run ids");
  sweep_cmd->add_flag("--overwrite", sweep.overwrite, "start --out afresh if it exists");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "no progress bar, no closing summary");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : msim::kBadInput;
  }
  hamilton::logger()->set_level(spdlog::level::from_str(log_level));
  study.plots = !no_plots;

  if (*run_cmd) return msim::guarded("run", [&] { return msim::run_command(run); });
  if (*sweep_cmd) return msim::guarded("sweep", [&] { return msim::sweep_command(sweep); });
  if (*study_cmd) return msim::guarded("study", [&] { return msim::study_command(study); });
  if (*types_cmd) return msim::guarded("types", [&] { return msim::types_command(type_name); });
  return msim::guarded("check", [&] { return msim::check_command(check_model); });
}
