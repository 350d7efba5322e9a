#include "study_table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "hamilton/errors.hpp"

namespace msim {

std::string fmt(double x, const char* format) {
  if (!std::isfinite(x)) return "nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

void write_study_csv(const std::string& path, const std::string& model,
                     const std::vector<StudyRow>& rows) {
  std::ofstream f(path);
  if (!f) throw hamilton::OutputError(path + ": cannot write the study table");
  f << "model,scheme,dt,rtol,steps,completed,failure_time,traj_err_final,traj_err_max,"
       "energy_max_abs,energy_rms,energy_final,energy_projected_max_abs,position_max_abs,"
       "position_rms,velocity_max_abs,velocity_rms,newton_total,newton_per_step,newton_max,"
       "internal_steps,step_seconds_median,us_per_step,repeats,energy_growth_time,energy_norm,"
       "energy_projected_rms\n";
  for (const auto& r : rows) {
    const auto& s = r.summary;
    const double per_step = s.steps ? r.median_step_seconds / double(s.steps) : 0.0;
    f << model << ',' << r.scheme << ',' << fmt(r.dt, "%.6g") << ','
      << (r.rtol ? fmt(*r.rtol, "%.3g") : std::string()) << ',' << s.steps << ','
      << (s.completed ? "true" : "false") << ','
      << (s.failure ? fmt(s.failure->time, "%.6g") : std::string()) << ',' << fmt(r.error.final)
      << ',' << fmt(r.error.max) << ',' << fmt(s.energy.max_abs) << ',' << fmt(s.energy.rms())
      << ',' << fmt(s.energy.final) << ',' << fmt(s.energy_projected.max_abs) << ','
      << fmt(s.position.max_abs) << ',' << fmt(s.position.rms()) << ',' << fmt(s.velocity.max_abs)
      << ',' << fmt(s.velocity.rms()) << ',' << s.newton_iterations_total << ','
      << fmt(s.step_attempts ? double(s.newton_iterations_total) / double(s.step_attempts) : 0.0,
             "%.3f")
      << ',' << s.newton_iterations_max << ',' << s.internal_steps << ','
      << fmt(r.median_step_seconds, "%.6g") << ',' << fmt(per_step * 1e6, "%.4g") << ','
      << r.repetitions << ','
      << (s.energy_growth_time ? fmt(*s.energy_growth_time, "%.6g") : std::string()) << ','
      << fmt(s.energy.norm()) << ',' << fmt(s.energy_projected.rms()) << '\n';
  }
  if (!f) throw hamilton::OutputError(path + ": write failed");
}

}  // namespace msim
