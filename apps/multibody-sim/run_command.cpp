#include "run_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>

#include "exit_codes.hpp"
#include "hamilton/csv_writer.hpp"
#include "hamilton/joint_csv_writer.hpp"
#include "hamilton/observer_chain.hpp"
#include "hamilton/pose_csv_writer.hpp"
#include "hamilton/reaction_csv_writer.hpp"
#include "html_player.hpp"
#include "model/load_model.hpp"
#include "progress_bar.hpp"
#include "summary_json.hpp"

namespace msim {

int run_command(const RunArgs& args) {
  hamilton::Model model = hamilton::load_model(args.model);
  const hamilton::SchemeSpec spec = scheme_spec(model, args.overrides);
  hamilton::RunOptions options = run_options(model, args.overrides);
  std::unique_ptr<hamilton::Scheme> scheme = hamilton::make_scheme(model.system, spec);
  options.progress = progress_bar(!args.quiet);
  if (args.step_reduction) options.step_reduction.enabled = true;
  options.project_velocities = args.project_velocities;

  std::unique_ptr<hamilton::CsvWriter> csv;
  if (!args.out.empty()) csv = std::make_unique<hamilton::CsvWriter>(args.out);
  std::unique_ptr<hamilton::ReactionCsvWriter> reactions;
  if (!args.reactions.empty())
    reactions = std::make_unique<hamilton::ReactionCsvWriter>(args.reactions, *scheme);
  std::unique_ptr<hamilton::JointCsvWriter> joints;
  if (!args.joints.empty()) joints = std::make_unique<hamilton::JointCsvWriter>(args.joints);
  std::unique_ptr<hamilton::PoseCsvWriter> poses;
  if (!args.poses.empty()) poses = std::make_unique<hamilton::PoseCsvWriter>(args.poses);
  std::unique_ptr<hamilton::viewer::HtmlPlayer> html;
  if (!args.html.empty())
    html = std::make_unique<hamilton::viewer::HtmlPlayer>(args.html, model, options.dt,
                                                          options.duration);
  hamilton::ObserverChain observers;
  observers.add(poses.get());
  observers.add(html.get());
  observers.add(csv.get());
  observers.add(reactions.get());
  observers.add(joints.get());
  const hamilton::RunSummary summary =
      hamilton::simulate(model.system, *scheme, model.initial.state, options,
                         observers.empty() ? nullptr : &observers);
  csv.reset();  // flush and close before reporting
  reactions.reset();
  joints.reset();
  if (poses) poses->close();
  if (html)
    html->finish(scheme->description(), summary.failure
                                            ? std::optional<std::string>(summary.failure->reason)
                                            : std::nullopt);

  const nlohmann::json j =
      summary_json(model, args.model, scheme->description(), summary, options.step_reduction);
  if (!args.summary_json.empty()) write_json(j, args.summary_json);
  if (!args.quiet && args.summary_json != "-") std::fputs(summary_text(j).c_str(), stdout);
  if (!summary.completed) {
    std::fprintf(stderr, "multibody-sim run: %s: simulation failed: %s\n", args.model.c_str(),
                 summary.failure->reason.c_str());
    return kSimulationFailed;
  }
  return kSuccess;
}

}  // namespace msim
