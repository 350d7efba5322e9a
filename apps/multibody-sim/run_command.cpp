#include "run_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>

#include "exit_codes.hpp"
#include "hamilton/csv_writer.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/joint_csv_writer.hpp"
#include "hamilton/observer_chain.hpp"
#include "hamilton/output_file.hpp"
#include "hamilton/pose_csv_writer.hpp"
#include "hamilton/reaction_csv_writer.hpp"
#include "hamilton/step_failure.hpp"
#include "html_player.hpp"
#include "interrupt.hpp"
#include "model/load_model.hpp"
#include "progress_bar.hpp"
#include "summary_json.hpp"

namespace msim {

namespace {

// The run's observers; a write that fails (a full disk) stops the run at
// the next step boundary, like a signal, instead of ending it by an
// exception that would leave no summary. The first such error is kept.
class CheckedObservers final : public hamilton::Observer {
 public:
  CheckedObservers(hamilton::Observer& inner, InterruptHandler& interrupt)
      : inner_(inner), interrupt_(interrupt) {}
  void on_start(const hamilton::System& system, const hamilton::State& s0) override {
    guard([&] { inner_.on_start(system, s0); });
  }
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator& m) override {
    if (!error) guard([&] { inner_.on_step(s, sample, m); });
  }
  std::optional<std::string> error;

 private:
  template <class F>
  void guard(F&& write) {
    try {
      write();
    } catch (const hamilton::OutputError& e) {
      error = e.what();
      interrupt_.stop();
    }
  }
  hamilton::Observer& inner_;
  InterruptHandler& interrupt_;
};

// Closes `file` (flush, close), keeping the first error.
template <class File>
void close_checked(File* file, std::optional<std::string>& error) {
  if (!file) return;
  try {
    file->close();
  } catch (const hamilton::OutputError& e) {
    if (!error) error = e.what();
  }
}

int run(const RunArgs& args) {
  hamilton::Model model = hamilton::load_model(args.model);
  hamilton::SchemeSpec spec = scheme_spec(model, args.overrides);
  spec.multipliers = !args.reactions.empty();  // the reduced step recovers them only then
  hamilton::RunOptions options = run_options(model, args.overrides);
  std::unique_ptr<hamilton::Scheme> scheme = hamilton::make_scheme(model.system, spec);
  options.progress = progress_bar(!args.quiet);
  if (args.step_reduction) options.step_reduction.enabled = true;
  options.project_velocities = args.project_velocities;

  // Every output is opened before the first step: a bad path fails now.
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
  std::unique_ptr<hamilton::OutputFile> summary_file;
  if (!args.summary_json.empty())
    summary_file = std::make_unique<hamilton::OutputFile>(args.summary_json, "the JSON summary");

  hamilton::ObserverChain chain;
  chain.add(poses.get());
  chain.add(html.get());
  chain.add(csv.get());
  chain.add(reactions.get());
  chain.add(joints.get());
  InterruptHandler interrupt;
  CheckedObservers observers(chain, interrupt);
  options.cancel = &interrupt.flag();
  hamilton::RunSummary summary = hamilton::simulate(model.system, *scheme, model.initial.state,
                                                    options, chain.empty() ? nullptr : &observers);
  if (options.progress && !summary.completed) options.progress(1.0);  // clears the bar's line

  std::optional<std::string> output_error = observers.error;
  close_checked(csv.get(), output_error);
  close_checked(reactions.get(), output_error);
  close_checked(joints.get(), output_error);
  close_checked(poses.get(), output_error);
  const int signal = interrupt.signal();
  if (summary.failure && summary.failure->status == hamilton::StepStatus::Interrupted) {
    hamilton::Failure& f = *summary.failure;
    f.reason = observers.error ? *observers.error + "; the run stopped: " + f.reason
                               : hamilton::describe_interruption(f.time, f.step,
                                                                 InterruptHandler::name(signal));
  }
  if (html) {
    try {
      html->finish(scheme->description(), summary.failure
                                              ? std::optional<std::string>(summary.failure->reason)
                                              : std::nullopt);
    } catch (const hamilton::OutputError& e) {
      if (!output_error) output_error = e.what();
    }
  }

  nlohmann::json j =
      summary_json(model, args.model, scheme->description(), summary, options.step_reduction);
  j["output_error"] = output_error ? nlohmann::json(*output_error) : nlohmann::json();
  if (summary_file) {
    try {
      write_json(j, *summary_file);
    } catch (const hamilton::OutputError& e) {
      if (!output_error) output_error = e.what();
    }
  }
  if (!args.quiet && args.summary_json != "-") {
    std::fputs(summary_text(j).c_str(), stdout);
    if (std::fflush(stdout) != 0 && !output_error) output_error = "stdout: write failed";
  }
  if (output_error) {
    std::fprintf(stderr, "multibody-sim run: %s: error: %s\n", args.model.c_str(),
                 output_error->c_str());
    return kOutputError;
  }
  if (!summary.completed) {
    std::fprintf(stderr, "multibody-sim run: %s: %s: %s\n", args.model.c_str(),
                 signal ? "stopped" : "simulation failed", summary.failure->reason.c_str());
    return signal ? 128 + signal : kSimulationFailed;
  }
  return kSuccess;
}

}  // namespace

int run_command(const RunArgs& args) {
  try {
    return run(args);
  } catch (const hamilton::ModelFileError&) {
    throw;
  } catch (const hamilton::ModelError& e) {
    // A model error found by an option or an output (--joints on a model
    // without joint coordinates) names the model like the loader's do.
    const std::string what = e.what();
    if (what.compare(0, args.model.size(), args.model) == 0) throw;
    throw hamilton::ModelError(args.model + ": " + what);
  }
}

}  // namespace msim
