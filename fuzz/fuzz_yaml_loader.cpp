// libFuzzer target: the YAML model loader. Any input must either load or be
// refused with a ModelError; anything else escaping (another exception, a
// crash, a hang, a leak) is a bug that the fuzzer reports.
//
// Inputs are read as if they were models/fuzz.yaml, so that an `include:` of
// "urdf/ur5_robot.urdf" (as in the seed models) finds the real robot files.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_quiet.hpp"
#include "hamilton/errors.hpp"
#include "model/yaml_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = hamilton::fuzz::silence_logging();
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hamilton::load_yaml_model_from_string(text, HAMILTON_MODELS_DIR "/fuzz.yaml");
  } catch (const hamilton::ModelError&) {
    // refused with a located reason: what bad input must get
  }
  return 0;
}
