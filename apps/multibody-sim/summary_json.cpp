#include "summary_json.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "hamilton/errors.hpp"

namespace msim {

namespace {

nlohmann::json stats(const hamilton::SeriesStats& s) {
  return {{"rms", s.rms()}, {"max_abs", s.max_abs}, {"norm", s.norm()}, {"final", s.final}};
}

// JSON has no NaN or infinity: write them as null rather than invalid text.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

void sanitize(nlohmann::json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) j = nullptr;
  if (j.is_structured())
    for (auto& v : j) sanitize(v);
}

}  // namespace

nlohmann::json summary_json(const hamilton::Model& model, const std::string& model_path,
                            const std::string& scheme_description, const hamilton::RunSummary& s,
                            const hamilton::StepReduction& reduction) {
  nlohmann::json j;
  j["model"] = model_path;
  j["model_name"] = model.name;
  j["scheme"] = s.scheme;
  j["scheme_description"] = scheme_description;
  j["dt"] = s.dt;
  j["duration"] = s.duration;
  j["steps"] = s.steps;
  j["internal_steps"] = s.internal_steps;
  j["completed"] = s.completed;
  if (s.failure) {
    const auto& f = *s.failure;
    j["failure"] = {{"time", f.time},
                    {"step", f.step},
                    {"status", hamilton::to_string(f.status)},
                    {"reason", f.reason}};
    // The equation with the largest residual, when the failure has one.
    if (!f.component.empty())
      j["failure"]["worst"] = {
          {"component", f.component}, {"equation", f.equation}, {"residual", number(f.residual)}};
    else
      j["failure"]["worst"] = nullptr;
  } else
    j["failure"] = nullptr;
  j["energy"] = stats(s.energy);
  j["energy"]["scale"] = s.energy_scale;
  j["energy"]["initial"] = s.initial_energy;
  j["energy"]["growth_onset"] = {
      {"threshold", hamilton::MetricsAccumulator::kEnergyGrowthThreshold},
      {"time", s.energy_growth_time ? nlohmann::json(*s.energy_growth_time) : nlohmann::json()}};
  // The energy account (docs/theory.md, energy accounts): J, and the
  // balance relative to the scale like dE; the growth onset is judged on it.
  j["energy_balance"] = stats(s.balance);
  j["energy_balance"]["change"] = s.energy.final * s.energy_scale;
  j["energy_balance"]["dissipated"] = s.work.dissipated;
  j["energy_balance"]["supplied"] = s.work.supplied;
  j["energy_balance"]["balance"] = s.balance.final * s.energy_scale;
  j["energy_balance"]["exact"] = s.energy_account_exact;
  j["energy_projected"] = stats(s.energy_projected);
  j["constraint"] = {{"position_rms", s.position.rms()},
                     {"position_max_abs", s.position.max_abs},
                     {"velocity_rms", s.velocity.rms()},
                     {"velocity_max_abs", s.velocity.max_abs}};
  j["newton"] = {
      {"iterations_total", s.newton_iterations_total},
      {"iterations_max", s.newton_iterations_max},
      {"iterations_per_step",
       number(s.step_attempts ? double(s.newton_iterations_total) / double(s.step_attempts)
                              : 0.0)}};
  j["step_reduction"] = {{"enabled", reduction.enabled},
                         {"max_halvings", reduction.max_halvings},
                         {"reductions", s.step_reductions},
                         {"reduced_steps", s.reduced_steps},
                         {"smallest_step", s.smallest_step}};
  if (s.contacts)  // contacts and joint limits (docs/theory.md, unilateral constraints)
    j["contacts"] = {{"impacts", s.contacts->impacts},
                     {"rests", s.contacts->rests},
                     {"releases", s.contacts->releases},
                     {"impact_energy_loss", s.contacts->impact_loss},
                     {"friction_work", s.contacts->friction_work},
                     {"friction_slides", s.contacts->slides},
                     {"friction_sticks", s.contacts->sticks},
                     {"min_gap", number(s.contacts->min_gap)}};
  j["wall_seconds"] = s.wall_seconds;
  j["step_seconds"] = s.step_seconds;
  j["seconds_per_step"] = s.seconds_per_step();
  j["initial_conditions"] = {{"position_moved", model.consistency.position_moved},
                             {"velocity_moved", model.consistency.velocity_moved}};
  j["units"] = {{"time", "s"},
                {"energy", "relative to energy.scale (J)"},
                {"energy_balance",
                 "rms, max_abs, norm, final relative to energy.scale; change, "
                 "dissipated, supplied, balance in J"},
                {"position_constraint", "constraint units (m for surfaces)"},
                {"velocity_constraint", "constraint units per s"}};
  sanitize(j);
  return j;
}

std::string summary_text(const nlohmann::json& j) {
  auto num = [](const nlohmann::json& v, const char* fmt) {
    if (v.is_null()) return std::string("n/a");
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  std::ostringstream o;
  o << "model       " << j["model"].get<std::string>() << "\n";
  o << "scheme      " << j["scheme"].get<std::string>() << " ("
    << j["scheme_description"].get<std::string>() << "), dt " << num(j["dt"], "%g") << " s, "
    << num(j["duration"], "%g") << " s, " << j["steps"].get<long>() << " steps\n";
  // Variable-step schemes (adaptive endpoint, SUNDIALS) take their own steps.
  if (j["internal_steps"].get<long>() != j["steps"].get<long>())
    o << "internal    " << j["internal_steps"].get<long>() << " steps of the integrator\n";
  if (j["completed"].get<bool>())
    o << "result      completed\n";
  else
    o << "result      " << (j["failure"]["status"] == "interrupted" ? "INTERRUPTED" : "FAILED")
      << ": " << j["failure"]["reason"].get<std::string>() << "\n";
  const auto& e = j["energy"];
  const auto& ep = j["energy_projected"]["max_abs"];
  // The discrete energy is exact; the physical one (v projected onto the
  // velocity constraint) is what a user compares with other tools: it leads
  // when the two differ by more than 10x.
  const bool physical_first = !ep.is_null() && !e["max_abs"].is_null() &&
                              ep.get<double>() > 10.0 * e["max_abs"].get<double>();
  if (physical_first)
    o << "energy      max |dE| " << num(ep, "%.3e")
      << " with v projected onto the velocity constraint (physical; relative to "
      << num(e["scale"], "%.6g") << " J); the scheme's discrete energy: max "
      << num(e["max_abs"], "%.3e") << ", rms " << num(e["rms"], "%.3e") << "\n";
  else
    o << "energy      max |dE| " << num(e["max_abs"], "%.3e") << ", rms " << num(e["rms"], "%.3e")
      << " (relative to " << num(e["scale"], "%.6g") << " J); projected onto the velocity "
      << "constraint: max " << num(ep, "%.3e") << "\n";
  // Work done by non-conservative elements: the balance, which the growth
  // onset is judged on, is what stays at round-off.
  const auto& b = j["energy_balance"];
  const bool works = (!b["dissipated"].is_null() && b["dissipated"].get<double>() != 0.0) ||
                     (!b["supplied"].is_null() && b["supplied"].get<double>() != 0.0);
  if (works)
    o << "work        E - E0 " << num(b["change"], "%.6g") << " J, dissipated "
      << num(b["dissipated"], "%.6g") << " J, supplied " << num(b["supplied"], "%.6g")
      << " J; balance E - E0 + dissipated - supplied: max " << num(b["max_abs"], "%.3e")
      << " (relative), final " << num(b["balance"], "%.3e") << " J"
      << (b["exact"].get<bool>() ? "" : " (work estimated from the output states)") << "\n";
  if (!e["growth_onset"]["time"].is_null())
    o << "            " << (works ? "|E - E0 + dissipated - supplied|" : "|dE|") << " passed "
      << num(e["growth_onset"]["threshold"], "%g")
      << " at t = " << num(e["growth_onset"]["time"], "%.4g") << " s\n";
  const auto& c = j["constraint"];
  o << "constraint  position max " << num(c["position_max_abs"], "%.3e") << ", velocity max "
    << num(c["velocity_max_abs"], "%.3e") << "\n";
  if (j.contains("contacts")) {
    const auto& k = j["contacts"];
    o << "contacts    " << k["impacts"].get<long>() << " impacts (" << k["rests"].get<long>()
      << " came to rest), " << k["releases"].get<long>() << " releases; impacts took "
      << num(k["impact_energy_loss"], "%.6g") << " J; smallest gap " << num(k["min_gap"], "%.3e")
      << " m\n";
    if (k.contains("friction_work") &&
        (k["friction_slides"].get<long>() > 0 || k["friction_work"].get<double>() != 0.0))
      o << "friction    took " << num(k["friction_work"], "%.6g") << " J; "
        << k["friction_slides"].get<long>() << " stick-to-slide and "
        << k["friction_sticks"].get<long>() << " slide-to-stick switches\n";
  }
  const auto& sr = j["step_reduction"];
  if (sr["reductions"].get<long>() > 0)
    o << "reductions  " << sr["reductions"].get<long>() << " step halvings, "
      << sr["reduced_steps"].get<long>() << " reduced steps, smallest "
      << num(sr["smallest_step"], "%g") << " s\n";
  const auto& n = j["newton"];
  o << "iterations  " << n["iterations_total"].get<long>() << " ("
    << num(n["iterations_per_step"], "%.2f") << " per step, max " << n["iterations_max"].get<int>()
    << ")\n";
  o << "time        " << num(j["step_seconds"], "%.4g") << " s stepping ("
    << num(nlohmann::json(j["seconds_per_step"].get<double>() * 1e6), "%.3g") << " us/step), "
    << num(j["wall_seconds"], "%.4g") << " s wall\n";
  return o.str();
}

void write_json(const nlohmann::json& j, const std::string& path) {
  hamilton::OutputFile file(path, "the JSON summary");
  write_json(j, file);
}

void write_json(const nlohmann::json& j, hamilton::OutputFile& file) {
  file.write(j.dump(2) + "\n");
  file.close();
}

}  // namespace msim
