// libFuzzer target: the URDF importer (TinyXML, urdfdom and our mapping).
// Any input must either load or be refused with a ModelError; anything else
// escaping (another exception, a crash, a hang, a leak) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_quiet.hpp"
#include "hamilton/errors.hpp"
#include "model/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = hamilton::fuzz::silence_logging();
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hamilton::load_urdf_model_from_string(text, "fuzz.urdf");
  } catch (const hamilton::ModelError&) {
    // refused with a located reason: what bad input must get
  }
  return 0;
}
