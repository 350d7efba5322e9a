// `multibody-sim study --quick` on the bowl: the files it promises exist,
// and its numbers show what is known independently of the code:
// - the endpoint and implicit schemes are second order: the trajectory error
//   falls by 4 per halving of dt (the implicit energy error too);
// - the endpoint scheme conserves energy to round-off and holds g = 0;
// - CVODE on the paper's minimal-coordinate ODE is a different method, yet
//   at rtol 1e-8 it agrees with the endpoint-based reference to ~1e-7;
// - the midpoint variant diverges near t = 4.2 s for every dt (the paper).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_directory.hpp"

namespace {

namespace fs = std::filesystem;

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  if (std::getline(f, line)) header = split(line);
  while (std::getline(f, line)) {
    const auto cells = split(line);
    Row r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

// Reads the output of the CTest fixture study_quick_bowl (one study run,
// `multibody-sim study models/bowl.yaml --quick`, shared by these checks).
class StudyQuick : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = STUDY_QUICK_DIR;
    rows_ = read_csv(dir_ / "study.csv");
  }
  // The rows of one scheme, in the order written (dt or rtol decreasing).
  static std::vector<Row> of(const std::string& scheme) {
    std::vector<Row> out;
    for (const auto& r : rows_)
      if (r.at("scheme") == scheme) out.push_back(r);
    return out;
  }
  static double num(const Row& r, const std::string& column) { return std::stod(r.at(column)); }
  static fs::path dir_;
  static std::vector<Row> rows_;
};

fs::path StudyQuick::dir_;
std::vector<Row> StudyQuick::rows_;

TEST_F(StudyQuick, WritesTableSummaryAndPlots) {
  ASSERT_TRUE(fs::exists(dir_ / "study.csv")) << dir_;
  // 4 step sizes for endpoint, endpoint-o4, endpoint-o4-reduced, midpoint,
  // implicit; 3 tolerances for endpoint-adaptive, cvode, cvode-bdf, ida.
  EXPECT_EQ(rows_.size(), 5u * 4u + 4u * 3u);
  EXPECT_TRUE(fs::exists(dir_ / "study_summary.txt"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  for (const char* png : {"wp_trajectory.png", "wp_energy.png", "wp_constraint.png",
                          "error_vs_dt.png", "energy_rms_vs_dt.png", "energy_vs_time.png"})
    EXPECT_GT(fs::file_size(dir_ / png), 5000u) << png;
}

// The composed step: error ratio 16 per halving (to the reference), the
// invariants exact; the adaptive rows complete with exact invariants too.
TEST_F(StudyQuick, EndpointOrder4IsFourthOrderWithExactEnergyAndConstraint) {
  const auto rows = of("endpoint-o4");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i + 2 < rows.size(); ++i) {  // the finest is near the reference's floor
    const double ratio = num(rows[i], "traj_err_final") / num(rows[i + 1], "traj_err_final");
    EXPECT_NEAR(std::log2(ratio), 4.0, 0.3) << "dt " << rows[i].at("dt");
  }
  for (const char* scheme : {"endpoint-o4", "endpoint-adaptive"})
    for (const auto& r : of(scheme)) {
      EXPECT_EQ(r.at("completed"), "true") << scheme;
      EXPECT_LT(num(r, "energy_max_abs"), 1e-13) << scheme;
      EXPECT_LT(num(r, "position_max_abs"), 1e-14) << scheme;
    }
}

// The reduced rows solve the same discrete equations by other unknowns: the
// same trajectory errors (to the Newton tolerance), the invariants exact.
TEST_F(StudyQuick, ReducedOrder4RowsMatchTheAugmentedOnes) {
  const auto augmented = of("endpoint-o4");
  const auto reduced = of("endpoint-o4-reduced");
  ASSERT_EQ(reduced.size(), augmented.size());
  for (std::size_t i = 0; i < reduced.size(); ++i) {
    EXPECT_EQ(reduced[i].at("completed"), "true");
    EXPECT_NEAR(num(reduced[i], "traj_err_final"), num(augmented[i], "traj_err_final"),
                1e-3 * num(augmented[i], "traj_err_final") + 1e-12)
        << "dt " << reduced[i].at("dt");
    EXPECT_LT(num(reduced[i], "energy_max_abs"), 1e-13);
    EXPECT_LT(num(reduced[i], "position_max_abs"), 1e-14);
  }
}

TEST_F(StudyQuick, EndpointIsSecondOrderWithExactEnergyAndConstraint) {
  const auto rows = of("endpoint");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(num(rows[i], "dt"), 2.0 * num(rows[i + 1], "dt"));
    const double ratio = num(rows[i], "traj_err_max") / num(rows[i + 1], "traj_err_max");
    EXPECT_NEAR(ratio, 4.0, 0.3) << "dt " << rows[i].at("dt");
    const double final_ratio = num(rows[i], "traj_err_final") / num(rows[i + 1], "traj_err_final");
    EXPECT_NEAR(final_ratio, 4.0, 0.3) << "dt " << rows[i].at("dt");
  }
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("completed"), "true");
    EXPECT_LT(num(r, "energy_max_abs"), 1e-12);
    EXPECT_LT(num(r, "position_max_abs"), 1e-13);
    EXPECT_EQ(num(r, "repeats"), 1);
  }
}

TEST_F(StudyQuick, ImplicitIsSecondOrderInTrajectoryAndEnergy) {
  const auto rows = of("implicit");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    EXPECT_NEAR(num(rows[i], "traj_err_max") / num(rows[i + 1], "traj_err_max"), 4.0, 0.3);
    EXPECT_NEAR(num(rows[i], "energy_max_abs") / num(rows[i + 1], "energy_max_abs"), 4.0, 0.3);
  }
}

TEST_F(StudyQuick, CvodeConvergesToTheSameReference) {
  // Errors shrink with the tolerance, and the tightest CVODE run, an
  // independent method and formulation, lands within 1e-6 of the reference.
  const auto rows = of("cvode");
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i)
    EXPECT_GT(num(rows[i], "traj_err_max"), 10.0 * num(rows[i + 1], "traj_err_max"));
  EXPECT_LT(num(rows.back(), "traj_err_max"), 1e-6);
  EXPECT_EQ(rows.back().at("rtol"), "1e-08");
}

TEST_F(StudyQuick, MidpointDivergesNearFourSecondsAtEveryStep) {
  const auto rows = of("midpoint");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("completed"), "false");
    EXPECT_NEAR(num(r, "failure_time"), 4.2, 0.3);
    EXPECT_EQ(r.at("traj_err_max"), "nan");
  }
}

TEST_F(StudyQuick, ReferenceErrorIsFarBelowEveryErrorItJudges) {
  std::ifstream f(dir_ / "study_summary.txt");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto at = text.find("estimated error ");
  ASSERT_NE(at, std::string::npos) << text;
  const double estimate = std::stod(text.substr(at + 16));
  EXPECT_GT(estimate, 0.0);
  // 1000x below the 2nd-order rows, 10x below the 4th-order ones.
  for (const auto& r : rows_)
    if (r.at("completed") == "true") {
      const bool fourth = r.at("scheme").rfind("endpoint-", 0) == 0;
      EXPECT_GT(num(r, "traj_err_max"), (fourth ? 10.0 : 1000.0) * estimate)
          << r.at("scheme") << " " << r.at("dt");
    }
  // The reference is order 4 (Richardson of the composed step); near its
  // round-off at dt 0.3-1.25 ms its observed order dips below 4.
  const auto order_at = text.find("observed order of the endpoint scheme ");
  ASSERT_NE(order_at, std::string::npos) << text;
  const double order = std::stod(text.substr(order_at + 38));
  EXPECT_GT(order, 3.5);
  EXPECT_LT(order, 4.3);
}

}  // namespace

namespace {

// The four-bar with a spatial revolute closing the loop has 3 dependent
// rows: IDA, like the endpoint scheme and CVODE, leaves them out, and the
// study runs it (it used to refuse the model and be skipped).
TEST(Study, RunsIdaWithTheDependentRowsLeftOut) {
  std::ifstream in(std::string(MODELS_DIR) + "/S4_fourbar.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("type: in_plane_revolute");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("type: in_plane_revolute").size(), "type: revolute");
  const hamilton::testing::TempDirectory dir("study_ida");
  const fs::path model = dir.write("fourbar_redundant.yaml", text);
  const auto [code, out] = hamilton::testing::run_command(
      std::string(MULTIBODY_SIM) + " --log-level warn study " + model.string() +
      " --dts 0.01,0.005 --reference-dt 0.005 --duration 0.05 --schemes "
      "endpoint,ida --rtols 1e-6,1e-8 --no-plots --out-dir " +
      (dir / "out").string());
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(out.find("skipped ida"), std::string::npos) << out;
  const auto rows = read_csv(dir / "out" / "study.csv");
  ASSERT_EQ(rows.size(), 4u);  // two endpoint runs, two IDA runs
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("completed"), "true") << r.at("scheme") << " " << r.at("rtol");
    if (r.at("scheme") == "ida") {
      EXPECT_LT(std::stod(r.at("position_max_abs")), 1e-6);
    }
  }
}

}  // namespace
