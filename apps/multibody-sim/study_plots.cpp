#include "study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "hamilton/errors.hpp"

namespace msim {

namespace {

constexpr double kFloor = 1e-17;

// A plotted quantity: its data column and how to read it off a row.
struct Quantity {
  int column;
  const char* label;
  std::function<double(const StudyRow&)> value;
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {3, "trajectory error at the final time (relative)", [](auto& r) { return r.error.final; }},
      {4, "max trajectory error over the run (relative)", [](auto& r) { return r.error.max; }},
      {5, "max |dE| (relative energy change)", [](auto& r) { return r.summary.energy.max_abs; }},
      {6, "max |g| (position constraint)", [](auto& r) { return r.summary.position.max_abs; }},
      {7, "max |G v| (velocity constraint)", [](auto& r) { return r.summary.velocity.max_abs; }},
      {8, "rms dE (relative energy change)", [](auto& r) { return r.summary.energy.rms(); }},
  };
  return q;
}

const Quantity& quantity(int column) {
  return *std::find_if(quantities().begin(), quantities().end(),
                       [&](const Quantity& x) { return x.column == column; });
}

double floored(double x) { return std::isfinite(x) ? std::max(std::abs(x), kFloor) : NAN; }

struct Block {
  std::string title;
  std::vector<const StudyRow*> rows;
};

void write_blocks(const std::string& path, const std::vector<Block>& bs) {
  std::ofstream f(path);
  if (!f) throw hamilton::OutputError(path + ": cannot write plot data");
  f << "# dt wall_s traj_final traj_max energy_max pos_max vel_max energy_rms rtol\n";
  for (const auto& b : bs) {
    f << "# " << b.title << '\n';
    for (const StudyRow* r : b.rows) {
      f << fmt(r->dt, "%.6g") << ' ' << fmt(r->median_step_seconds, "%.6g");
      for (const auto& q : quantities()) f << ' ' << fmt(floored(q.value(*r)), "%.6e");
      f << ' ' << (r->rtol ? fmt(*r->rtol, "%.3g") : std::string("0")) << '\n';
    }
    f << "\n\n";
  }
}

// The same colour for a scheme in every plot, whichever schemes ran.
std::string colour(const std::string& scheme) {
  static const std::vector<std::pair<std::string, std::string>> colours = {
      {"endpoint", "#9400d3"},
      {"endpoint-o4", "#cc79a7"},
      {"endpoint-o6", "#882255"},
      {"endpoint-o8", "#332288"},
      {"endpoint-adaptive", "#117733"},
      {"endpoint-reduced", "#c77dff"},
      {"endpoint-o4-reduced", "#f4a6cf"},
      {"endpoint-o6-reduced", "#c06080"},
      {"endpoint-o8-reduced", "#7f73c9"},
      {"endpoint-adaptive-reduced", "#66c2a5"},
      {"midpoint", "#009e73"},
      {"implicit", "#56b4e9"},
      {"cvode", "#e69f00"},
      {"cvode-bdf", "#0072b2"},
      {"ida", "#d55e00"}};
  for (const auto& [name, c] : colours)
    if (name == scheme) return c;
  return "#000000";
}

std::string words(const std::vector<std::string>& names, bool colours) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += ' ';
    s += colours ? colour(n) : n;
  }
  return s;
}

std::vector<std::string> titles(const std::vector<Block>& bs) {
  std::vector<std::string> t;
  for (const auto& b : bs) t.push_back(b.title);
  return t;
}

const char* kHeader =
    "set terminal pngcairo size 1400,640 noenhanced\n"
    "set logscale xy\nset format y '%.0e'\nset format x '%.0e'\nset grid\n"
    "set key below horizontal\n";  // outside the panels: it covers no data

// One panel: `column` of `data` against column x_column, one line per block.
void panel(std::ofstream& g, const std::string& data, const std::vector<Block>& bs, int x_column,
           int column) {
  g << "schemes = '" << words(titles(bs), false) << "'\n"
    << "colours = '" << words(titles(bs), true) << "'\n"
    << "plot for [i=1:words(schemes)] '" << data << "' index (i-1) using " << x_column << ':'
    << column << " with linespoints pt 7 lc rgb word(colours, i) title word(schemes, i)";
}

void work_precision(const std::string& dir, const std::string& name, const std::string& title,
                    const std::vector<Block>& bs, const std::vector<int>& columns) {
  std::ofstream g(dir + "/" + name + ".gp");
  g << "# Work-precision: error against the stepping wall time (median of the repeats).\n"
    << kHeader << "set output '" << name << ".png'\n"
    << "set multiplot layout 1," << columns.size() << " title '" << title
    << " (lower left is better; exact zeros drawn at 1e-17)'\n"
    << "set xlabel 'wall time of the stepping (s)'\n";
  for (int c : columns) {
    g << "set ylabel '" << quantity(c).label << "'\n";
    panel(g, "wp.dat", bs, 2, c);
    g << '\n';
  }
  g << "unset multiplot\n";
}

// Order lines through the smallest-dt point of the first block whose value
// there is above round-off: the definitions of a and h0, and the plot terms.
std::pair<std::string, std::string> order_lines(const std::vector<Block>& bs, int column) {
  for (const auto& b : bs) {
    const StudyRow* finest = *std::min_element(b.rows.begin(), b.rows.end(),
                                               [](auto* x, auto* y) { return x->dt < y->dt; });
    const double e = quantity(column).value(*finest);
    if (!(std::isfinite(e) && std::abs(e) > 1e-13)) continue;
    return {"a = " + fmt(std::abs(e), "%.6e") + "; h0 = " + fmt(finest->dt, "%.6e") + "\n",
            ", a * (x / h0) with lines dt 2 lw 2 lc 'gray40' title 'order 1 (through " + b.title +
                ")', a * (x / h0)**2 with lines dt 3 lw 2 lc 'black' title 'order 2'"};
  }
  return {};
}

void error_vs_dt(const std::string& dir, const std::string& title, const std::vector<Block>& bs) {
  std::ofstream g(dir + "/error_vs_dt.gp");
  g << "# Errors against the step size (SUNDIALS: output interval), with order lines.\n"
    << kHeader << "set output 'error_vs_dt.png'\n"
    << "set multiplot layout 1,3 title '" << title << ": errors vs dt'\n"
    << "set xlabel 'time step dt (s)'\n";
  for (int c : {4, 5, 7}) {
    const auto [definitions, terms] = order_lines(bs, c);
    g << "set ylabel '" << quantity(c).label << "'\n" << definitions;
    panel(g, "dt_sweeps.dat", bs, 1, c);
    g << terms << '\n';
  }
  g << "unset multiplot\n";
}

}  // namespace

std::vector<std::string> write_study_plots(const std::string& dir, const std::string& model_title,
                                           const std::vector<StudyRow>& rows,
                                           const std::vector<std::string>& scheme_order,
                                           double series_dt,
                                           const std::vector<std::string>& traced) {
  // The title goes inside gnuplot's single quotes.
  std::string title = model_title;
  std::replace(title.begin(), title.end(), '\'', '"');
  std::vector<std::string> scripts;
  // Work-precision: each scheme's own sweep (dt for fixed-step, tolerance for SUNDIALS).
  std::vector<Block> wp;
  for (const auto& name : scheme_order) {
    Block b{name, {}};
    const bool sundials = std::any_of(rows.begin(), rows.end(), [&](const StudyRow& r) {
      return r.scheme == name && r.tolerance_sweep;
    });
    for (const auto& r : rows)
      if (r.scheme == name && r.summary.completed && r.tolerance_sweep == sundials)
        b.rows.push_back(&r);
    if (!b.rows.empty()) wp.push_back(std::move(b));
  }
  std::vector<Block> dts;
  for (const auto& name : scheme_order) {
    Block b{name, {}};
    for (const auto& r : rows)
      if (r.scheme == name && r.summary.completed && !r.tolerance_sweep) b.rows.push_back(&r);
    if (!b.rows.empty()) dts.push_back(std::move(b));
  }
  write_blocks(dir + "/wp.dat", wp);
  write_blocks(dir + "/dt_sweeps.dat", dts);
  if (!wp.empty()) {
    work_precision(dir, "wp_trajectory", title + ": trajectory error vs cost", wp, {3, 4});
    work_precision(dir, "wp_energy", title + ": energy error vs cost", wp, {5});
    work_precision(dir, "wp_constraint", title + ": constraint error vs cost", wp, {6, 7});
    scripts.insert(scripts.end(), {"wp_trajectory.gp", "wp_energy.gp", "wp_constraint.gp"});
  }
  if (!dts.empty()) {
    error_vs_dt(dir, title, dts);
    std::ofstream g(dir + "/energy_rms_vs_dt.gp");
    g << "# rms relative energy change against the step size, one line per scheme.\n"
      << "set terminal pngcairo size 900,650 noenhanced\nset output 'energy_rms_vs_dt.png'\n"
      << "set logscale xy\nset format y '%.0e'\nset grid\nset key outside right\n"
      << "set xlabel 'time step dt (s)'\nset ylabel 'rms energy change dE (relative)'\n"
      << "set title '" << title << ": rms energy change vs dt'\n";
    panel(g, "dt_sweeps.dat", dts, 1, 8);
    g << '\n';
    scripts.insert(scripts.end(), {"error_vs_dt.gp", "energy_rms_vs_dt.gp"});
  }
  if (!traced.empty()) {
    std::ofstream g(dir + "/energy_vs_time.gp");
    g << "# |dE| against time at one step size, one line per scheme.\n"
         "set terminal pngcairo size 900,650 noenhanced\n"
         "set output 'energy_vs_time.png'\n"
         "set datafile separator ','\n"
         "set logscale y\nset format y '%.0e'\nset grid\nset key outside right\n"
         "set xlabel 'time t (s)'\nset ylabel '|dE| (relative energy change)'\n"
      << "set title '" << title << ": energy change vs time at dt = " << series_dt << " s'\n"
      << "schemes = '" << words(traced, false) << "'\n"
      << "colours = '" << words(traced, true) << "'\n"
      << "plot for [i=1:words(schemes)] 'energy_vs_time.csv' using 2:(strcol(1) eq "
         "word(schemes, i) ? (abs($3) > 1e-17 ? abs($3) : 1e-17) : NaN) with lines lc rgb "
         "word(colours, i) title word(schemes, i)\n";
    scripts.push_back("energy_vs_time.gp");
  }
  return scripts;
}

}  // namespace msim
