#include "check_command.hpp"

#include <cstdio>

#include "exit_codes.hpp"
#include "hamilton/redundancy.hpp"
#include "model/load_model.hpp"

namespace msim {

int check_command(const std::string& model_path) {
  const hamilton::Model model = hamilton::load_model(model_path);
  const hamilton::System& sys = model.system;
  std::printf("model        %s%s%s\n", model_path.c_str(), model.name.empty() ? "" : " ",
              model.name.empty() ? "" : ("(" + model.name + ")").c_str());
  std::printf("bodies       %zu\n", sys.bodies().size());
  for (const auto& b : sys.bodies())
    std::printf("  %-20s %-12s %2d coordinates, mass %g kg\n", b->name().c_str(),
                std::string(b->type()).c_str(), b->coordinate_count(), b->mass());
  std::printf("joints       %zu\n", sys.constraints().size());
  for (std::size_t c = 0; c < sys.constraints().size(); ++c) {
    const auto& j = *sys.constraints()[c];
    std::printf("  %-20s %-18s %d row(s)\n", j.name().c_str(), std::string(j.type()).c_str(),
                j.rows());
  }
  std::printf("effects      %zu\n", sys.potentials().size() + sys.forces().size());
  for (const auto& p : sys.potentials())
    std::printf("  %-20s %s (potential)\n", p->name().c_str(), std::string(p->type()).c_str());
  for (const auto& f : sys.forces())
    std::printf("  %-20s %s (force)\n", f->name().c_str(), std::string(f->type()).c_str());
  const hamilton::RedundancyReport red = hamilton::find_redundant_rows(sys, model.initial.state);
  const int independent = sys.constraint_count() - static_cast<int>(red.dependent_rows.size());
  std::printf("coordinates  %d\nconstraints  %d rows\ndegrees of freedom %d\n",
              sys.coordinate_count(), sys.constraint_count(), sys.coordinate_count() - independent);
  if (!red.checked)
    std::printf("redundant constraints: none possible (%s)\n", red.note.c_str());
  else if (red.dependent_rows.empty())
    std::printf("redundant constraints: none (rank %d)\n", red.rank);
  else {
    std::printf("redundant constraints: %zu row(s), dropped by the endpoint/midpoint schemes:\n",
                red.dependent_rows.size());
    for (const auto& o : red.dependent)
      std::printf("  %-20s %s\n", o.component.c_str(), o.equation.c_str());
  }
  const auto& c = model.consistency;
  if (c.moved_given_values())
    std::printf(
        "initial conditions projected onto the constraints: positions moved %.3e m, "
        "velocities %.3e m/s\n",
        c.position_moved, c.velocity_moved);
  else
    std::printf("initial conditions consistent (free coordinates solved from the constraints)\n");
  return kSuccess;
}

}  // namespace msim
