// multibody-sim as a user runs it: exit codes, one-line errors naming the
// file, line and field, the JSON summary, a failed run's outputs, the study.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_directory.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using hamilton::testing::TempDirectory;
using Result = hamilton::testing::CommandResult;

Result sim(const std::string& args) {
  return hamilton::testing::run_command(std::string(MULTIBODY_SIM) + " " + args);
}

std::string model(const char* name) { return std::string(MODELS_DIR) + "/" + name; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

TEST(Cli, RunBowlWritesSummaryAndCsv) {
  const TempDirectory d("cli");
  const Result r = sim("run " + model("bowl.yaml") + " --out " + (d / "b.csv").string() +
                       " --summary-json " + (d / "b.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("completed"));
  const auto j = read_json(d / "b.json");
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_EQ(j["steps"].get<long>(), 5000);
  EXPECT_LT(j["energy"]["max_abs"].get<double>(), 1e-12);
  EXPECT_LT(j["constraint"]["position_max_abs"].get<double>(), 1e-13);
  for (const char* key : {"rms", "max_abs", "norm", "final"}) {
    EXPECT_TRUE(j["energy"].contains(key));
    EXPECT_TRUE(j["energy_projected"].contains(key));
  }
  for (const char* key : {"iterations_total", "iterations_max"})
    EXPECT_TRUE(j["newton"].contains(key));
  EXPECT_GT(j["seconds_per_step"].get<double>(), 0.0);
  std::ifstream csv(d / "b.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,particle.x,particle.y,particle.z,particle.x_dot", 0), 0u) << header;
  long rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 5001);  // the initial state and every step
}

TEST(Cli, SummaryToStdout) {
  const Result r = sim("run " + model("bowl.yaml") + " --duration 0.1 --summary-json -");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps"].get<long>(), 100);
}

// The endpoint step's unknowns: auto (the default) runs the reduced step on
// a small tree and the summary says so; where it cannot (contacts, the
// midpoint scheme) auto falls back without a word, and an explicit reduced
// warns why.
TEST(Cli, FormulationAutoByDefaultAndItsFallbacks) {
  const std::string pendulum = "run " + model("S2_double_pendulum.yaml") + " --duration 0.05";
  auto description = [](const Result& r) {
    return nlohmann::json::parse(r.out)["scheme_description"].get<std::string>();
  };
  Result r = sim(pendulum + " --summary-json -");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(description(r), HasSubstr("reduced"));
  r = sim(pendulum + " --formulation augmented --summary-json -");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(description(r), Not(HasSubstr("reduced")));
  for (const std::string& quiet : {"run " + model("bouncing_ball.yaml") + " --duration 0.05 -q",
                                   pendulum + " --scheme midpoint -q"}) {
    r = sim(quiet);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, Not(HasSubstr("[warning]"))) << quiet;
    r = sim(quiet + " --formulation reduced");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("[warning] formulation reduced does not apply")) << quiet;
  }
}

TEST(Cli, MidpointFailureIsReportedWithItsTime) {
  const TempDirectory d("cli");
  const Result r = sim("run " + model("bowl.yaml") + " --scheme midpoint --out " +
                       (d / "m.csv").string() + " --summary-json " + (d / "m.json").string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("energy diverged"));
  const auto j = read_json(d / "m.json");
  EXPECT_FALSE(j["completed"].get<bool>());
  const double t_fail = j["failure"]["time"].get<double>();
  EXPECT_GT(t_fail, 1.0);
  EXPECT_LT(t_fail, 5.0);
  EXPECT_LT(j["energy"]["growth_onset"]["time"].get<double>(), t_fail);
  // The CSV so far is whole: one row per completed step, none after the failure.
  std::ifstream csv(d / "m.csv");
  std::string line, last;
  long rows = -1;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, j["steps"].get<long>() + 1);
  // 15 columns: t, q (3), v (3), E, dE, E_minus_E0, dissipated, supplied, balance, g, gdot
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 14);
}

// A damped model: dE leaves 1e-3 within the first steps, but the energy
// balance (E - E0 + dissipated, docs/theory.md, energy accounts) stays at
// round-off, so the growth alarm stays silent; the CSV carries the account.
TEST(Cli, DampedModelReportsItsEnergyBalance) {
  const TempDirectory d("cli");
  const Result r =
      sim("run " + model("spring_mass_damper_chain.yaml") + " --duration 1 --dt 0.005 --out " +
          (d / "c.csv").string() + " --summary-json " + (d / "c.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("work        E - E0"));
  EXPECT_THAT(r.out, Not(HasSubstr("passed")));
  const auto j = read_json(d / "c.json");
  EXPECT_GT(j["energy"]["max_abs"].get<double>(), 1e-3);
  EXPECT_TRUE(j["energy"]["growth_onset"]["time"].is_null());
  const auto& b = j["energy_balance"];
  EXPECT_TRUE(b["exact"].get<bool>());
  EXPECT_LT(b["max_abs"].get<double>(), 1e-13);
  EXPECT_GT(b["dissipated"].get<double>(), 0.01);
  EXPECT_EQ(b["supplied"].get<double>(), 0.0);
  EXPECT_NEAR(b["change"].get<double>(), -b["dissipated"].get<double>(), 1e-12);
  std::ifstream csv(d / "c.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr(",E,dE,E_minus_E0,dissipated,supplied,balance"));
  while (std::getline(csv, line)) last = line;
  std::vector<double> row;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  ASSERT_EQ(row.size(), 1u + 24u + 6u);  // t, 12 coordinates and 12 rates, E .. balance
  EXPECT_NEAR(row[28], b["dissipated"].get<double>(), 1e-15);
  EXPECT_LT(std::abs(row[30]), 1e-12);
}

TEST(Cli, BadModelGivesOneLineWithFileLineField) {
  const TempDirectory d("cli");
  const fs::path bad = d.write("bad.yaml",
                               "bodies:\n  - name: p\n    type: particle\n    mass: -1\n"
                               "    position: [0, 0, 0]\n");
  const Result r = sim("run " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr(bad.string() + ":4:"));
  EXPECT_THAT(r.out, HasSubstr("bodies[0].mass"));
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(Cli, MissingFileUnknownSchemeAndBadOptions) {
  Result r = sim("run /nonexistent/model.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("/nonexistent/model.yaml"));
  r = sim("run " + model("bowl.yaml") + " --scheme euler");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown scheme 'euler'"));
  r = sim("run " + model("bowl.yaml") + " --dt -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("--dt"));
  r = sim("run");
  EXPECT_EQ(r.code, 2);
}

TEST(Cli, UnwritableOutput) {
  const Result r = sim("run " + model("bowl.yaml") + " --out /nonexistent/dir/x.csv");
  EXPECT_EQ(r.code, 4);
  EXPECT_THAT(r.out, HasSubstr("/nonexistent/dir/x.csv"));
}

// A run whose first step fails (Newton): the iterations of the failed
// attempt count in the total, the maximum and the per-step average alike,
// so the average never exceeds the maximum.
TEST(Cli, FailedRunIterationsAverageIsNotAboveTheMaximum) {
  const TempDirectory d("cli");
  const Result r = sim("run " + model("hard_cases/stiff_spring_chain.yaml") +
                       " --duration 1 -q --summary-json " + (d / "f.json").string());
  EXPECT_EQ(r.code, 3) << r.out;
  const auto n = read_json(d / "f.json")["newton"];
  EXPECT_GT(n["iterations_total"].get<long>(), 0);
  EXPECT_LE(n["iterations_per_step"].get<double>(), n["iterations_max"].get<int>());
  EXPECT_GT(n["iterations_max"].get<int>(), 0);
}

TEST(Cli, VersionAndTypes) {
  EXPECT_THAT(sim("--version").out, HasSubstr("multibody-sim 0."));
  const Result all = sim("types");
  EXPECT_EQ(all.code, 0);
  for (const char* line : {"revolute ", "rigid_body ", "spring ", "torus "})
    EXPECT_THAT(all.out, HasSubstr(line));
  const Result one = sim("types spring");
  EXPECT_EQ(one.code, 0);
  EXPECT_THAT(one.out, HasSubstr("stiffness"));
  EXPECT_THAT(one.out, HasSubstr("N/m"));
  const Result bad = sim("types revolut");
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.out, HasSubstr("did you mean 'revolute'"));
}

TEST(Cli, HelpExplains) {
  const Result r = sim("run --help");
  EXPECT_EQ(r.code, 0);
  for (const char* word :
       {"--scheme", "--dt", "--out", "--summary-json", "endpoint", "midpoint", ".urdf"})
    EXPECT_THAT(r.out, HasSubstr(word));
  EXPECT_THAT(sim("check --help").out, HasSubstr(".urdf"));
}

// --joints: every joint with coordinates of its own gets a column per
// coordinate and one per rate; the first row is the file's initial state.
TEST(Cli, JointCoordinatesCsv) {
  const TempDirectory d("cli");
  const Result r = sim("run " + model("joint_gallery.yaml") + " --duration 0.01 -q --joints " +
                       (d / "j.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(d / "j.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, names.emplace_back(), ',');) {
  }
  for (std::stringstream v(first); std::getline(v, values.emplace_back(), ',');) {
  }
  names.pop_back();
  values.pop_back();
  ASSERT_EQ(names.size(), values.size()) << header;
  auto value = [&](const std::string& column) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == column) return std::stod(values[i]);
    ADD_FAILURE() << "no column " << column << " in " << header;
    return 0.0;
  };
  // 1 + 2 x (3 + 2 + 1 + 1 + 2 + 3 + 1 + 1) coordinates.
  EXPECT_EQ(names.size(), 29u) << header;
  EXPECT_EQ(value("t"), 0.0);
  EXPECT_EQ(value("shaft.displacement"), 0.0);
  EXPECT_DOUBLE_EQ(value("shaft.displacement_dot"), 0.5);  // the sleeve's given velocity
  EXPECT_DOUBLE_EQ(value("table.y_dot"), 0.4);
  EXPECT_DOUBLE_EQ(value("axle_a.angle_dot"), 2.0);
  EXPECT_DOUBLE_EQ(value("axle_b.angle_dot"), -1.0);
  for (const char* column :
       {"ball_joint.rx", "hooke.angle_y", "hinge.angle", "rail.displacement", "table.angle_dot"})
    EXPECT_EQ(value(column), 0.0) << column;
  EXPECT_EQ(header.find("weld"), std::string::npos);  // no coordinates, no column
  int rows = 1;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 11);  // t = 0 and 10 steps
}

TEST(Cli, CheckReportsTheModel) {
  const Result r = sim("check " + model("bowl.yaml"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("degrees of freedom 2"));
  EXPECT_THAT(r.out, HasSubstr("point_on_surface"));
}

TEST(Cli, QuickStudyWritesTableAndPlots) {
  const TempDirectory scratch("cli");
  const fs::path d = scratch / "study";
  const Result r = sim("study " + model("bowl.yaml") +
                       " --quick --schemes endpoint,implicit,cvode " + "--out-dir " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "study.csv"));
  std::ifstream csv(d / "study.csv");
  std::string line;
  long rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4 + 4 + 3);  // endpoint, implicit: 4 step sizes; cvode: 3 tolerances
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_GT(fs::file_size(d / "energy_rms_vs_dt.png"), 1000u);
    EXPECT_GT(fs::file_size(d / "energy_vs_time.png"), 1000u);
  }
}

TEST(Cli, CheckReportsAUrdfWithYamlAdditions) {
  const Result r = sim("check " + model("S4_fourbar_urdf.yaml"));
  ASSERT_EQ(r.code, 0) << r.out;
  // Three hinged rods, 12 coordinates each; 3 x 6 director rows, 3 x 5
  // hinge rows and the 2 of the in-plane loop closure: 36 - 35 = 1.
  for (const char* line :
       {"bodies       3", "coordinates  36", "constraints  35 rows", "degrees of freedom 1",
        "redundant constraints: none (rank 35)", "gravity      on",
        "C                    "
        "in_plane_revolute  2 row(s)",
        "initial conditions consistent as given", "first step   endpoint, dt 0.001 s: done"})
    EXPECT_THAT(r.out, HasSubstr(line));
}

TEST(Cli, CheckFailsOnAModelWhoseFirstStepFails) {
  const TempDirectory d("cli");
  const fs::path f =
      d.write("one_iteration.yaml",
              "bodies:\n  - {name: p, type: particle, mass: 1, position: [1, 0, free], "
              "velocity: [0, 1, free]}\n"
              "joints:\n  - {name: bowl, type: point_on_surface, body: p, surface: "
              "{type: paraboloid, a: 0.5}}\n"
              "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n"
              "simulation: {newton: {max_iterations: 1, polish: false}}\n");
  const Result r = sim("check " + f.string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("first step   endpoint, dt 0.001 s: FAILED"));
  EXPECT_THAT(r.out, HasSubstr("gravity      on"));
}

TEST(Cli, CheckRefusesASchemeThatDoesNotApply) {
  const TempDirectory d("cli");
  const fs::path f =
      d.write("implicit_pendulum.yaml", "include:\n  urdf: " + model("urdf/double_pendulum.urdf") +
                                            "\nsimulation: {scheme: implicit}\n");
  const Result r = sim("check " + f.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("implicit"));
}

// --html and --poses: opened before the run (an unwritable one fails at
// once, exit 4), the page written whole; the study's chosen run writes one,
// a pair it does not run is refused before any run.
TEST(Cli, PlayerPageAndPoses) {
  const TempDirectory d("cli");
  const Result bad = sim("run " + model("bowl.yaml") + " --html /nonexistent/dir/p.html");
  EXPECT_EQ(bad.code, 4) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("/nonexistent/dir/p.html"));
  EXPECT_THAT(bad.out, Not(HasSubstr("result      completed")));
  const Result r = sim("run " + model("bowl.yaml") + " -q --duration 1 --poses " +
                       (d / "p.csv").string() + " --html " + (d / "p.html").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream poses(d / "p.csv");
  std::string header;
  std::getline(poses, header);
  EXPECT_EQ(header,
            "t,particle.x,particle.y,particle.z,particle.qw,particle.qx,particle.qy,particle.qz");
  if (fs::exists(d / "p.html")) {  // a build without npm has no page and says so instead
    EXPECT_GT(fs::file_size(d / "p.html"), 100000u);
    EXPECT_FALSE(fs::exists(d / "p.html.part"));
  } else {
    ADD_FAILURE() << "no page: " << r.out;
  }
  const fs::path s = d / "study_html";
  const Result none =
      sim("study " + model("bowl.yaml") + " --quick --schemes endpoint --no-plots " +
          "--html midpoint,0.01 --out-dir " + s.string());
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_THAT(none.out, HasSubstr("--html: the study has no run of 'midpoint' at dt 0.01 s"));
  const Result study =
      sim("study " + model("bowl.yaml") + " --quick --schemes endpoint --no-plots " +
          "--html endpoint,0.005 --out-dir " + s.string());
  ASSERT_EQ(study.code, 0) << study.out;
  EXPECT_TRUE(fs::exists(s / "endpoint_dt0.005.html"));
}

}  // namespace

// A step too large for Newton (S1 at dt = 0.5 s): without step reduction a
// failure that names the step, time, reason and equation, with the CSV so
// far whole and exit 3; with --step-reduction (or the model's
// simulation.step_reduction) it completes and counts every halving.
TEST(Cli, LargeStepFailsClearlyOrIsReduced) {
  const TempDirectory d("cli");
  const std::string base = "run " + model("S1_pendulum.yaml") + " --dt 0.5 --duration 5";
  const Result fail =
      sim(base + " --out " + (d / "f.csv").string() + " --summary-json " + (d / "f.json").string());
  EXPECT_EQ(fail.code, 3) << fail.out;
  EXPECT_THAT(fail.out, HasSubstr("simulation failed: Newton did not converge"));
  const auto j = read_json(d / "f.json");
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["failure"]["step"].get<long>(), j["steps"].get<long>() + 1);
  EXPECT_DOUBLE_EQ(j["failure"]["time"].get<double>(), 0.5 * j["steps"].get<double>());
  EXPECT_EQ(j["failure"]["status"].get<std::string>(), "not converged");
  EXPECT_EQ(j["failure"]["worst"]["component"].get<std::string>(), "rod1");
  EXPECT_THAT(j["failure"]["worst"]["equation"].get<std::string>(), HasSubstr("momentum balance"));
  EXPECT_EQ(j["step_reduction"]["reductions"].get<long>(), 0);
  std::ifstream csv(d / "f.csv");
  std::string line;
  long rows = -1;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, j["steps"].get<long>() + 1);  // the initial row and one per completed step

  const Result ok = sim(base + " --step-reduction --summary-json " + (d / "r.json").string());
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_THAT(ok.out, HasSubstr("step reduced to 0.25 s"));
  const auto r = read_json(d / "r.json");
  EXPECT_TRUE(r["completed"].get<bool>());
  EXPECT_EQ(r["steps"].get<long>(), 10);
  EXPECT_GT(r["step_reduction"]["reductions"].get<long>(), 0);
  EXPECT_LT(r["step_reduction"]["smallest_step"].get<double>(), 0.5);
  EXPECT_LT(r["energy"]["max_abs"].get<double>(), 1e-10);

  // The same from the model file.
  std::ifstream in(model("S1_pendulum.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("simulation:\n"), 12,
               "simulation:\n  step_reduction: {max_halvings: 6, grow_after: 2}\n");
  d.write("s1_reduced.yaml", yaml);
  const Result m =
      sim("run " + (d / "s1_reduced.yaml").string() + " --dt 0.5 --duration 5 -q --summary-json -");
  EXPECT_EQ(m.code, 0) << m.out;
  EXPECT_THAT(m.out, HasSubstr("\"max_halvings\": 6"));
}

// ------------------------------------------------ interrupts, full disks

namespace interrupts {

// Starts multibody-sim with `args` as a real child process (stdout and
// stderr to `log`); returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> argv{const_cast<char*>(MULTIBODY_SIM)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(MULTIBODY_SIM, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until `file` holds at least `bytes` (the run is under way).
void wait_for_output(const fs::path& file, std::uintmax_t bytes) {
  for (int i = 0; i < 20000; ++i) {  // 20 s at most: a failure, not a hang
    std::error_code ec;
    if (fs::file_size(file, ec) >= bytes && !ec) return;
    usleep(1000);
  }
  ADD_FAILURE() << file << " did not grow";
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);) out.push_back(line);
  return out;
}

class Signals : public ::testing::TestWithParam<int> {};

// A 10^6-step run (bowl, 1000 s at dt 1 ms) stopped by SIGINT, SIGTERM or
// SIGHUP: exit 128 + signal, every CSV row whole (the file ends with a
// newline, every row has the header's columns), and the summary says it
// was interrupted, by which signal, where; its step count matches the rows.
TEST_P(Signals, EndTheRunAtAStepBoundaryWithEverythingWritten) {
  const int sig = GetParam();
  const TempDirectory d("cli_signal_" + std::to_string(sig));
  const pid_t pid = spawn({"run", model("bowl.yaml"), "--duration", "1000", "--out",
                           (d / "run.csv").string(), "--summary-json", (d / "run.json").string(),
                           "--reactions", (d / "reactions.csv").string(), "-q"},
                          d / "log.txt");
  wait_for_output(d / "run.csv", 200'000);  // past stdio's buffer: rows are being written
  kill(pid, sig);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);

  const std::vector<std::string> rows = lines_of(d / "run.csv");
  ASSERT_GT(rows.size(), 2u);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (std::size_t i = 1; i < rows.size(); ++i)
    ASSERT_EQ(columns(rows[i]), columns(rows[0])) << "row " << i << ": " << rows[i];
  std::ifstream raw(d / "run.csv", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.back(), '\n');

  const nlohmann::json j = read_json(d / "run.json");
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["failure"]["status"], "interrupted");
  const std::string name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
  EXPECT_THAT(j["failure"]["reason"].get<std::string>(), HasSubstr("interrupted by " + name));
  const long steps = j["steps"].get<long>();
  EXPECT_EQ(static_cast<long>(rows.size()), steps + 2);  // header, initial state, one per step
  EXPECT_EQ(j["failure"]["step"].get<long>(), steps + 1);
  // Header, the initial state, one row per step.
  EXPECT_EQ(static_cast<long>(lines_of(d / "reactions.csv").size()), steps + 2)
      << "every writer stopped at the same step";
  EXPECT_TRUE(j["output_error"].is_null());
  EXPECT_THAT(lines_of(d / "log.txt").back(), HasSubstr("stopped: interrupted by " + name));
}

INSTANTIATE_TEST_SUITE_P(Cli, Signals, ::testing::Values(SIGINT, SIGTERM, SIGHUP));

// A second signal ends the process at once. Both are delivered while the
// process is stopped (SIGSTOP), so the second surely comes before the run
// could end by the first: the process dies of it.
TEST(Cli, SecondSignalEndsTheProcessAtOnce) {
  const TempDirectory d("cli_second_signal");
  const pid_t pid =
      spawn({"run", model("bowl.yaml"), "--duration", "1000", "--out", (d / "run.csv").string()},
            d / "log.txt");
  wait_for_output(d / "run.csv", 200'000);
  kill(pid, SIGSTOP);
  kill(pid, SIGINT);
  kill(pid, SIGTERM);
  kill(pid, SIGCONT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exited with " << WEXITSTATUS(status);
  EXPECT_TRUE(WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM) << WTERMSIG(status);
}

// A full disk (/dev/full) for any output: exit 4 with a line naming the
// file, and the summary still written, saying what failed.
TEST(Cli, FullDiskIsExitFourNamingTheFileAfterTheSummary) {
  const TempDirectory d("cli");
  for (const char* option : {"--out", "--reactions", "--joints"}) {
    const std::string m =
        std::string(option) == "--joints" ? model("S1_pendulum.yaml") : model("bowl.yaml");
    const fs::path json = d / (std::string(option + 2) + "_full.json");
    const Result r = sim("run " + m + " --duration 1 " + option + " /dev/full --summary-json " +
                         json.string() + " -q");
    EXPECT_EQ(r.code, 4) << option << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr("/dev/full: writing the")) << option;
    EXPECT_THAT(r.out, HasSubstr("(No space left on device)")) << option;
    const nlohmann::json j = read_json(json);
    EXPECT_THAT(j["output_error"].get<std::string>(), HasSubstr("/dev/full")) << option;
    EXPECT_FALSE(j["completed"].get<bool>()) << option << ": the run stopped at the failed write";
  }
  const Result r = sim("run " + model("bowl.yaml") + " --summary-json /dev/full -q");
  EXPECT_EQ(r.code, 4);
  EXPECT_THAT(r.out, HasSubstr("/dev/full: writing the JSON summary failed"));
}

// The summary's path is opened before the first step: a bad one fails at
// once, before a long run, and no simulation output is printed.
TEST(Cli, SummaryPathIsCheckedBeforeTheRun) {
  const Result r = sim("run " + model("bowl.yaml") +
                       " --duration 100000 --summary-json /nonexistent/dir/s.json");
  EXPECT_EQ(r.code, 4);
  EXPECT_THAT(r.out, HasSubstr("/nonexistent/dir/s.json: cannot write the JSON summary"));
  EXPECT_THAT(r.out, Not(HasSubstr("result")));
}

// dt and duration from the command line are checked like the model's.
TEST(Cli, StepCountsThatCannotBeFormedAreRefusedNamingTheOption) {
  const std::string m = model("bowl.yaml");
  for (const auto& [args, reason] : std::vector<std::pair<std::string, std::string>>{
           {"--dt 10 --duration 1", "--dt, --duration: the step dt = 10 s is longer"},
           {"--dt 1e-20 --duration 1", "--dt, --duration: duration 1 s / dt 1e-20 s"},
           {"--duration 1e19", "--duration (with the model's dt): duration 1e+19 s"},
           {"--dt 1e-310", "--dt (with the model's duration): duration 5 s / dt 1e-310 s"},
           {"--dt -1", "--dt (with the model's duration): the step dt must be a positive"}}) {
    const Result r = sim("run " + m + " -q " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_THAT(r.out, HasSubstr(m + ": " + reason)) << args;
  }
}

}  // namespace interrupts
