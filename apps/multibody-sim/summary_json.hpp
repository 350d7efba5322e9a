#pragma once
// The run summary as JSON (fields documented in docs/cli.md) and as the
// short human-readable block printed after a run.

#include <nlohmann/json.hpp>
#include <string>

#include "hamilton/output_file.hpp"
#include "hamilton/simulator.hpp"
#include "model/model.hpp"

namespace msim {

nlohmann::json summary_json(const hamilton::Model& model, const std::string& model_path,
                            const std::string& scheme_description, const hamilton::RunSummary& s,
                            const hamilton::StepReduction& reduction = {});
std::string summary_text(const nlohmann::json& summary);
// Writes to `path`, or stdout for "-", and closes it; throws OutputError.
void write_json(const nlohmann::json& j, const std::string& path);
void write_json(const nlohmann::json& j, hamilton::OutputFile& file);

}  // namespace msim
