#pragma once
// multibody-sim check MODEL: load a model and say what it contains.

#include <string>

namespace msim {

int check_command(const std::string& model_path);

}  // namespace msim
