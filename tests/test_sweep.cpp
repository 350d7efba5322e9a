// multibody-sim sweep as a user runs it: parameters reach the model (the
// bowl's z = a x^2 + b y^2 holds for each row's a), rows agree with
// `multibody-sim run` of the same model, any number of threads and MPI
// processes write the same table byte for byte, a killed sweep resumes to
// the same table, and bad parameters are one-line errors before any run.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_directory.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using hamilton::testing::TempDirectory;
using Result = hamilton::testing::CommandResult;

Result sim(const std::string& args) {
  return hamilton::testing::run_command(std::string(MULTIBODY_SIM) + " " + args);
}

std::string model(const char* name) { return std::string(MODELS_DIR) + "/" + name; }

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The table as rows of cells, keyed by column name.
std::vector<std::map<std::string, std::string>> table(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else
        cell += c;
    }
    cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(f, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

long data_rows(const fs::path& p) {
  const std::string t = read(p);
  return static_cast<long>(std::count(t.begin(), t.end(), '\n')) - 1;
}

// The bowl over two surface parameters and two step sizes.
std::string bowl_sweep(const std::string& extra = "") {
  return "model: " + model("bowl.yaml") +
         "\n"
         "set: {simulation.duration: 1.0}\n"
         "parameters:\n"
         "  - path: joints[bowl].surface.a\n"
         "    values: [0.25, 0.5, 1.0]\n"
         "  - path: simulation.dt\n"
         "    values: [0.002, 0.001]\n"
         "record:\n"
         "  summary: [steps, end_time, energy_max, position_max]\n"
         "  quantities:\n"
         "    - {name: x, body: particle, position: x}\n"
         "    - {name: y, body: particle, position: y}\n"
         "    - {name: z, body: particle, position: z}\n"
         "    - {name: zmax, body: particle, position: z, at: max}\n" +
         extra;
}

TEST(Sweep, ParametersReachTheModel) {
  const TempDirectory d("sweep_reach");
  d.write("s.yaml", bowl_sweep());
  const Result r = sim("sweep " + (d / "s.yaml").string() + " --out " + (d / "r.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("6 runs"));
  const auto rows = table(d / "r.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("run"), std::to_string(i));
    EXPECT_EQ(row.at("completed"), "1");
    EXPECT_EQ(row.at("failure"), "");
    // The grid, the last parameter fastest.
    const std::vector<std::string> as = {"0.25", "0.5", "1.0"};
    EXPECT_EQ(row.at("joints[bowl].surface.a"), as[i / 2]);
    EXPECT_EQ(row.at("simulation.dt"), i % 2 ? "0.001" : "0.002");
    // The particle is on this row's bowl: z = a x^2 + b y^2 (b stays 0.5).
    const double a = std::stod(row.at("joints[bowl].surface.a"));
    const double x = std::stod(row.at("x")), y = std::stod(row.at("y")), z = std::stod(row.at("z"));
    EXPECT_NEAR(z, a * x * x + 0.5 * y * y, 1e-12) << "run " << i;
    EXPECT_EQ(std::stol(row.at("steps")), std::lround(1.0 / std::stod(row.at("simulation.dt"))));
    EXPECT_DOUBLE_EQ(std::stod(row.at("end_time")), 1.0);
    // Released at x = 1 with little speed: z stays near its start a.
    EXPECT_NEAR(std::stod(row.at("zmax")), a, 0.05 * a);
    EXPECT_LT(std::stod(row.at("energy_max")), 1e-12);
  }
}

TEST(Sweep, EachRunsTrajectoryEndsWhereItsRowSays) {
  const TempDirectory d("sweep_trajectories");
  d.write("s.yaml", bowl_sweep("  trajectories: runs\n"));
  ASSERT_EQ(sim("sweep " + (d / "s.yaml").string() + " -q --out " + (d / "r.csv").string()).code,
            0);
  const auto rows = table(d / "r.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto steps = table(d / "runs" / ("run-" + std::to_string(i) + ".csv"));
    ASSERT_EQ(steps.size(), std::stoul(rows[i].at("steps")) + 1);  // the initial state too
    EXPECT_NEAR(std::stod(steps.back().at("particle.x")), std::stod(rows[i].at("x")), 1e-12);
    EXPECT_NEAR(std::stod(steps.back().at("t")), 1.0, 1e-12);
  }
}

TEST(Sweep, AnInlineModelFallsAsItShould) {
  // A free particle under gravity g from rest: z(1 s) = -g / 2 (the step
  // equations are exact for a constant force), for each swept g.
  const TempDirectory d("sweep_inline");
  d.write("s.yaml",
          "model:\n"
          "  bodies:\n"
          "    - {name: p, type: particle, mass: 2.0, position: [0, 0, 0], velocity: [0, 0, 0]}\n"
          "  effects:\n"
          "    - {type: gravity, acceleration: [0, 0, -9.81]}\n"
          "  simulation: {dt: 0.01, duration: 1.0}\n"
          "parameters:\n"
          "  - {path: 'effects[gravity].acceleration[2]', values: [-1.0, -9.81, -24.79]}\n"
          "record:\n"
          "  quantities:\n"
          "    - {name: z, body: p, position: z}\n"
          "    - {name: vz, body: p, velocity: z}\n");
  const Result r = sim("sweep " + (d / "s.yaml").string() + " -q --out " + (d / "r.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto rows = table(d / "r.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    const double g = -std::stod(row.at("effects[gravity].acceleration[2]"));
    EXPECT_NEAR(std::stod(row.at("z")), -0.5 * g, 1e-12 * g) << g;
    EXPECT_NEAR(std::stod(row.at("vz")), -g, 1e-12 * g) << g;
  }
  // An error in the inline model names the sweep file and the field in it.
  d.write("bad.yaml",
          "model:\n  bodies:\n    - {name: p, type: particle, mass: 2.0, position: [0, 0, 0]}\n"
          "parameters:\n  - {path: 'bodies[p].mass', values: [1.0, 0.0]}\n");
  const Result bad =
      sim("sweep " + (d / "bad.yaml").string() + " --out " + (d / "bad.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("bad.yaml:5:44: parameters[0].values[1]"));
  EXPECT_THAT(bad.out, HasSubstr("model.bodies[0].mass"));
}

TEST(Sweep, RowsAgreeWithRunOfTheSameModel) {
  // The sweep steps through the API's Simulation, `run` through simulate():
  // the same model must give the same metrics.
  const TempDirectory d("sweep_agree");
  d.write("s.yaml", bowl_sweep());
  ASSERT_EQ(sim("sweep " + (d / "s.yaml").string() + " -q --out " + (d / "r.csv").string()).code,
            0);
  const auto row = table(d / "r.csv")[3];  // a = 0.5 (the model's own), dt = 0.001
  ASSERT_EQ(row.at("joints[bowl].surface.a"), "0.5");
  const Result r = sim("run " + model("bowl.yaml") + " --duration 1 --dt 0.001 --summary-json " +
                       (d / "run.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream f(d / "run.json");
  const auto j = nlohmann::json::parse(f);
  EXPECT_DOUBLE_EQ(std::stod(row.at("energy_max")), j["energy"]["max_abs"].get<double>());
  EXPECT_DOUBLE_EQ(std::stod(row.at("position_max")),
                   j["constraint"]["position_max_abs"].get<double>());
}

TEST(Sweep, ReactionPeakAndJointAngleAgreeWithRunOutputs) {
  // The four-bar from a held crank angle and rate: the sweep's peak |F| at
  // joint A and final rocker angle against `run --reactions` / `--joints`
  // of the same model file with the same `initial:` (12 digits there).
  const TempDirectory d("sweep_reaction");
  std::ifstream src(model("S4_fourbar.yaml"));
  std::stringstream text;
  text << src.rdbuf()
       << "initial:\n  joint_positions: {A: 1.0471975511965976}\n"
          "  joint_velocities: {A: 4.0}\n";
  d.write("m.yaml", text.str());
  d.write("s.yaml",
          "model: m.yaml\n"
          "set: {initial.joint_positions.A: 1.0471975511965976,\n"
          "      simulation.duration: 1.0}\n"
          "parameters:\n"
          "  - {path: initial.joint_velocities.A, values: [1.0, 4.0]}\n"
          "record:\n"
          "  quantities:\n"
          "    - {name: peak, reaction: A, force: magnitude, at: max}\n"
          "    - {name: rocker, joint: D}\n");
  ASSERT_EQ(sim("sweep " + (d / "s.yaml").string() + " -q --out " + (d / "r.csv").string()).code,
            0);
  const auto row = table(d / "r.csv")[1];
  ASSERT_EQ(row.at("initial.joint_velocities.A"), "4.0");
  ASSERT_EQ(sim("run " + (d / "m.yaml").string() + " -q --duration 1 --reactions " +
                (d / "f.csv").string() + " --joints " + (d / "j.csv").string())
                .code,
            0);
  std::ifstream f(d / "f.csv");
  std::string line;
  double peak = 0.0;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    double t, fx, fy, fz;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &fx, &fy, &fz), 4);
    peak = std::max(peak, std::sqrt(fx * fx + fy * fy + fz * fz));
  }
  EXPECT_GT(peak, 20.6);  // more than the weight: the crank drives the loop
  EXPECT_NEAR(std::stod(row.at("peak")), peak, 1e-9 * peak);
  const auto joints = table(d / "j.csv");
  const double rocker = std::stod(joints.back().at("D.angle"));
  // The sweep unwraps; the joint CSV is in (-pi, pi].
  EXPECT_NEAR(std::remainder(std::stod(row.at("rocker")) - rocker, 2 * M_PI), 0.0, 1e-9);
}

TEST(Sweep, AnyNumberOfThreadsWritesTheSameTable) {
  const TempDirectory d("sweep_threads");
  d.write("s.yaml", bowl_sweep());
  for (const char* t : {"1", "3"}) {
    const Result r = sim("sweep " + (d / "s.yaml").string() + " --threads " + t + " --out " +
                         (d / (std::string("t") + t + ".csv")).string());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  EXPECT_EQ(read(d / "t1.csv"), read(d / "t3.csv"));
}

TEST(Sweep, RandomSamplesAreSeededAndInBounds) {
  const TempDirectory d("sweep_random");
  auto sweep = [&](int seed) {
    return "model: " + model("bowl.yaml") +
           "\nset: {simulation.duration: 0.01}\n"
           "parameters:\n"
           "  - samples: 20\n"
           "    seed: " +
           std::to_string(seed) +
           "\n"
           "    random:\n"
           "      - {path: 'bodies[particle].mass', uniform: [0.5, 2.0]}\n"
           "      - {path: 'effects[gravity].acceleration[2]', log_uniform: [-20, -1]}\n";
  };
  d.write("a.yaml", sweep(1));
  const Result bad = sim("sweep " + (d / "a.yaml").string() + " --out " + (d / "bad.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.out;  // a log interval must be above 0
  EXPECT_THAT(bad.out, HasSubstr("above 0"));
  auto fixed = [&](int seed) {
    std::string s = sweep(seed);
    s.replace(s.find("log_uniform: [-20, -1]"), 22, "uniform: [-20, -1]");
    s += "  - path: effects[gravity].acceleration[0]\n    values: [0.0]\n";
    return s;
  };
  d.write("a.yaml", fixed(1));
  d.write("b.yaml", fixed(2));
  for (const char* f : {"a", "b"})
    ASSERT_EQ(sim("sweep " + (d / (std::string(f) + ".yaml")).string() + " -q --out " +
                  (d / (std::string(f) + "1.csv")).string())
                  .code,
              0);
  ASSERT_EQ(
      sim("sweep " + (d / "a.yaml").string() + " -q --threads 2 --out " + (d / "a2.csv").string())
          .code,
      0);
  EXPECT_EQ(read(d / "a1.csv"), read(d / "a2.csv"));  // reproducible
  EXPECT_NE(read(d / "a1.csv"), read(d / "b1.csv"));  // another seed, other samples
  const auto rows = table(d / "a1.csv");
  ASSERT_EQ(rows.size(), 20u);
  double lo = 1e9, hi = -1e9;
  for (const auto& row : rows) {
    const double m = std::stod(row.at("bodies[particle].mass"));
    const double g = std::stod(row.at("effects[gravity].acceleration[2]"));
    EXPECT_TRUE(m >= 0.5 && m < 2.0) << m;
    EXPECT_TRUE(g >= -20 && g < -1) << g;
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    EXPECT_EQ(row.at("completed"), "1");
  }
  EXPECT_GT(hi - lo, 0.5);  // 20 samples spread over the interval
}

TEST(Sweep, BadParametersAreErrorsBeforeAnyRun) {
  const TempDirectory d("sweep_errors");
  auto expect_error = [&](const std::string& parameters, const std::vector<std::string>& says) {
    d.write("s.yaml", "model: " + model("double_pendulum_by_joint_angles.yaml") +
                          "\nparameters:\n" + parameters);
    const Result r = sim("sweep " + (d / "s.yaml").string() + " --out " + (d / "r.csv").string());
    EXPECT_EQ(r.code, 2) << r.out;
    for (const std::string& s : says) EXPECT_THAT(r.out, HasSubstr(s));
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;  // one line
    EXPECT_FALSE(fs::exists(d / "r.csv"));                                // nothing run
  };
  // A list entry that is not there: where in the sweep file, what there is.
  expect_error("  - path: bodies[rod3].mass\n    values: [1.0]\n",
               {"s.yaml:3:11", "no entry named 'rod3' in bodies", "did you mean 'rod1'?"});
  // A key the loader does not know: its did-you-mean, in the model file.
  expect_error("  - path: bodies[rod1].mas\n    values: [1.0]\n",
               {"gives an invalid model", "double_pendulum_by_joint_angles.yaml",
                "unknown key; did you mean 'mass'?"});
  // A value the model refuses, named by its place in the sweep file.
  expect_error("  - path: bodies[rod2].mass\n    values: [1.0, 2.0, -1.0]\n",
               {"s.yaml:4:24", "bodies[rod2].mass = -1.0 gives an invalid model",
                "bodies[1].mass: must be positive"});
  expect_error("  - path: joints[hinge1].frame_A.position[3]\n    values: [1.0]\n",
               {"joints[hinge1].frame_A.position has 3 entries, no [3]"});
  expect_error("  - path: initial..hinge1\n    values: [1.0]\n", {"is not a model path"});
  // The model's 5 s are shorter than the step.
  expect_error("  - path: simulation.dt\n    values: [0.001, 10.0]\n",
               {"s.yaml:4:21", "simulation.dt = 10.0 gives an invalid model",
                "longer than the duration 5 s"});
}

TEST(Sweep, ACombinationOnlyRunningFindsIsAFailedRow) {
  // dt = 0.5 s and a 0.4 s duration are each fine with the other's first
  // value; together the model is invalid: that run's row says why.
  const TempDirectory d("sweep_combination");
  d.write("s.yaml", "model: " + model("bowl.yaml") +
                        "\nparameters:\n"
                        "  - {path: simulation.dt, values: [0.001, 0.5]}\n"
                        "  - {path: simulation.duration, values: [1.0, 0.4]}\n");
  const Result r = sim("sweep " + (d / "s.yaml").string() + " --out " + (d / "r.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("1 failed"));
  const auto rows = table(d / "r.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (int i : {0, 1, 2}) EXPECT_EQ(rows[i].at("completed"), "1") << i;
  EXPECT_EQ(rows[3].at("completed"), "0");
  EXPECT_THAT(rows[3].at("failure"), HasSubstr("invalid model"));
  EXPECT_THAT(rows[3].at("failure"), HasSubstr("longer than the duration 0.4 s"));
}

TEST(Sweep, AFailedRunIsARowWithItsReason) {
  // The midpoint scheme's energy on the bowl diverges at about 4.2 s (the
  // paper's finding): 2 s complete, 5 s do not.
  const TempDirectory d("sweep_failed");
  d.write("s.yaml", "model: " + model("bowl.yaml") +
                        "\nset: {simulation.scheme: midpoint}\n"
                        "parameters:\n"
                        "  - {path: simulation.duration, values: [2.0, 5.0]}\n");
  const Result r = sim("sweep " + (d / "s.yaml").string() + " --out " + (d / "r.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto rows = table(d / "r.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("completed"), "1");
  EXPECT_EQ(rows[1].at("completed"), "0");
  EXPECT_THAT(rows[1].at("failure"), HasSubstr("energy diverged"));
  EXPECT_NEAR(std::stod(rows[1].at("steps")) * 0.001, 4.2, 0.1);
}

TEST(Sweep, ExistingTableIsRefusedUnlessResumedOrOverwritten) {
  const TempDirectory d("sweep_existing");
  d.write("s.yaml", bowl_sweep());
  const std::string base =
      "sweep " + (d / "s.yaml").string() + " -q --out " + (d / "r.csv").string();
  ASSERT_EQ(sim(base).code, 0);
  const Result again = sim(base);
  EXPECT_EQ(again.code, 2);
  EXPECT_THAT(again.out, HasSubstr("--resume continues it"));
  EXPECT_EQ(sim(base + " --overwrite").code, 0);
  // A table of another sweep is not resumed.
  d.write("other.yaml", bowl_sweep("    - {name: vx, body: particle, velocity: x}\n"));
  const Result other =
      sim("sweep " + (d / "other.yaml").string() + " --resume --out " + (d / "r.csv").string());
  EXPECT_EQ(other.code, 2);
  EXPECT_THAT(other.out, HasSubstr("not this sweep's"));
}

// The double pendulum over 32 starting angles, a few tens of ms each.
std::string pendulum_sweep() {
  return "model: " + model("double_pendulum_by_joint_angles.yaml") +
         "\nset: {simulation.duration: 1.0}\n"
         "parameters:\n"
         "  - {path: initial.joint_positions.hinge1, range: {from: -1.0, to: 1.0, count: 8}}\n"
         "  - {path: initial.joint_positions.hinge2, values: [-2.0, -1.0, 1.0, 2.0]}\n"
         "record:\n"
         "  quantities:\n"
         "    - {name: flip, joint: hinge2, first_time_abs_above: 3.141592653589793}\n"
         "    - {name: peak, reaction: hinge1, force: magnitude, at: max}\n";
}

TEST(SweepLong, ResumeAfterAKilledSweepGivesTheSameTable) {
  const TempDirectory d("sweep_resume");
  d.write("s.yaml", pendulum_sweep());
  const std::string out = (d / "r.csv").string();
  ASSERT_EQ(sim("sweep " + (d / "s.yaml").string() + " -q --out " + (d / "full.csv").string()).code,
            0);
  const std::string full = read(d / "full.csv");
  ASSERT_EQ(data_rows(d / "full.csv"), 32);

  // Kill a one-thread sweep once a few rows are in.
  const pid_t pid = fork();
  if (pid == 0) {
    execl(MULTIBODY_SIM, MULTIBODY_SIM, "sweep", (d / "s.yaml").c_str(), "-q", "--threads", "1",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until && !(fs::exists(out) && data_rows(out) >= 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it was killed";
  const long kept = data_rows(out);
  EXPECT_GE(kept, 3);
  EXPECT_LT(kept, 32);

  const Result r = sim("sweep " + (d / "s.yaml").string() + " --resume --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("from the table"));
  EXPECT_EQ(read(out), full);

  // A row torn by the kill (no line end) is dropped and run again.
  d.write("torn.csv", full.substr(0, full.find('\n', full.size() / 2) + 20));
  ASSERT_EQ(
      sim("sweep " + (d / "s.yaml").string() + " -q --resume --out " + (d / "torn.csv").string())
          .code,
      0);
  EXPECT_EQ(read(d / "torn.csv"), full);
}

#ifdef MPIEXEC
TEST(SweepMpi, TwoProcessesWriteTheSameTableAsThreads) {
  const TempDirectory d("sweep_mpi");
  const std::string sweep = std::string(MODELS_DIR) + "/sweeps/double_pendulum_angles.yaml";
  const Result a = sim("sweep " + sweep + " -q --out " + (d / "a.csv").string());
  ASSERT_EQ(a.code, 0) << a.out;
  const Result b = hamilton::testing::run_command(std::string(MPIEXEC) + " " + MPIEXEC_FLAGS +
                                                  " -n 2 " + MULTIBODY_SIM + " sweep " + sweep +
                                                  " --out " + (d / "b.csv").string());
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_THAT(b.out, HasSubstr("2 MPI processes"));
  EXPECT_GE(data_rows(d / "a.csv"), 16);
  EXPECT_EQ(read(d / "a.csv"), read(d / "b.csv"));
  // Some of these starts flip within 10 s and some do not.
  int flips = 0;
  for (const auto& row : table(d / "a.csv")) flips += row.at("flip_time").empty() ? 0 : 1;
  EXPECT_GT(flips, 0);
  EXPECT_LT(flips, 16);
}
#endif

}  // namespace
