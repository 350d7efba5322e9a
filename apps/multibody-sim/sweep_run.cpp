#include "sweep_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "hamilton/csv_writer.hpp"
#include "hamilton/observer_chain.hpp"
#include "model/yaml_loader.hpp"
#include "run_setup.hpp"
#include "sweep_record.hpp"

namespace msim {

namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point t0) {
  return std::chrono::duration<double>(clock::now() - t0).count();
}

// Undefined numbers (a threshold never crossed, no steps) are empty cells.
std::string number_cell(double x) { return std::isfinite(x) ? number_text(x) : std::string(); }

}  // namespace

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

SweepRunner::SweepRunner(const SweepSpec& spec, std::string table_dir)
    : spec_(spec), table_dir_(std::move(table_dir)) {}

std::string SweepRunner::header() const {
  std::string h = "run";
  for (const SweepParameter* p : spec_.parameters()) h += "," + p->path.text();
  h += ",completed";
  for (const std::string& s : spec_.summary) h += "," + s;
  for (const SweepQuantity& q : spec_.quantities) h += "," + q.name;
  return h + ",failure";
}

std::string SweepRunner::parameter_cells(long id) const {
  std::string out;
  for (const SweepValue& v : spec_.values(id)) {
    if (!out.empty()) out += ',';
    out += csv_cell(v.cell);
  }
  return out;
}

SweepRunner::Prepared SweepRunner::prepare(const std::vector<SweepValue>& values) const {
  hamilton::YamlField doc = hamilton::parse_yaml(spec_.model_text, spec_.model_source);
  if (spec_.inline_model) doc = hamilton::YamlMap(doc).required("model");
  auto write = [&](const SweepParameter& p, const SweepValue& v) {
    try {
      p.path.assign(doc.node(), v);
    } catch (const std::invalid_argument& e) {
      const hamilton::FieldLocation& w = p.where;
      throw SweepPathError(
          hamilton::ModelFileError(w.file, w.line, w.column, w.field, e.what()).what());
    }
  };
  for (const auto& [p, v] : spec_.fixed) write(p, v);
  const auto params = spec_.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) write(*params[i], values[i]);

  hamilton::Model model = hamilton::load_yaml_model(doc, spec_.model_source);
  Overrides o;
  o.energy_limit = spec_.energy_limit;
  const hamilton::RunOptions r = run_options(model, o);
  hamilton::SimulationOptions options;
  options.scheme = scheme_spec(model, o);
  options.dt = r.dt;
  options.energy_scale = r.energy_scale;
  options.energy_limit = r.energy_limit;
  options.step_reduction = r.step_reduction;
  return {hamilton::Simulation(std::move(model), options), r.duration};
}

RunRow SweepRunner::run(long id) const {
  RunRow row;
  row.id = id;
  const auto t0 = clock::now();
  std::string failure;
  std::vector<std::string> summary(spec_.summary.size());
  std::vector<std::string> quantities(spec_.quantities.size());
  try {
    Prepared p = prepare(spec_.values(id));
    SweepRecorder recorder(p.sim, spec_.quantities);
    std::unique_ptr<hamilton::CsvWriter> csv;
    if (!spec_.trajectories.empty())
      csv = std::make_unique<hamilton::CsvWriter>(
          (std::filesystem::path(table_dir_) / spec_.trajectories /
           ("run-" + std::to_string(id) + ".csv"))
              .string());
    hamilton::ObserverChain observers;
    observers.add(&recorder);
    observers.add(csv.get());
    row.load_seconds = seconds_since(t0);
    const auto t1 = clock::now();
    const hamilton::RunResult result = p.sim.run(p.duration, &observers);
    row.run_seconds = seconds_since(t1);
    csv.reset();  // closed (and checked) before the row says the run is done
    row.completed = result.completed();
    if (!row.completed) failure = result.last.reason;

    const hamilton::MetricsAccumulator* m = recorder.metrics();
    const double nan = std::nan("");
    const long steps = result.steps;
    for (std::size_t i = 0; i < spec_.summary.size(); ++i) {
      const std::string& c = spec_.summary[i];
      double x = nan;
      if (c == "steps")
        x = double(steps);
      else if (c == "end_time")
        x = p.sim.time();
      else if (c == "load_seconds")
        x = row.load_seconds;
      else if (c == "run_seconds")
        x = row.run_seconds;
      else if (c == "seconds_per_step")
        x = steps ? row.run_seconds / double(steps) : nan;
      else if (m && c == "energy_max")
        x = m->energy().max_abs;
      else if (m && c == "energy_rms")
        x = m->energy().rms();
      else if (m && c == "energy_final")
        x = m->energy().final;
      else if (m && c == "energy_projected_max")
        x = m->energy_projected().max_abs;
      else if (m && c == "balance_max")
        x = m->balance().max_abs;
      else if (m && c == "position_max")
        x = m->position().max_abs;
      else if (m && c == "velocity_max")
        x = m->velocity().max_abs;
      summary[i] = number_cell(x);
    }
    const std::vector<double> v = recorder.values();
    for (std::size_t i = 0; i < v.size(); ++i) quantities[i] = number_cell(v[i]);
  } catch (const hamilton::ModelError& e) {
    // Only running can tell (a combination of values the model refuses).
    failure = std::string("invalid model: ") + e.what();
    row.load_seconds = seconds_since(t0);
  }
  std::string line =
      std::to_string(id) + "," + parameter_cells(id) + "," + (row.completed ? "1" : "0");
  for (const std::string& c : summary) line += "," + c;
  for (const std::string& c : quantities) line += "," + c;
  row.line = line + "," + csv_cell(failure);
  return row;
}

}  // namespace msim
