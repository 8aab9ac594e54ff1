// libFuzzer target for the case reader and the model builder: every input either
// is a case or is refused with an InputError. Any other exception escapes and aborts, which
// libFuzzer reports as a crash, like the sanitizers' reports and its own timeouts and
// out-of-memory stops.

#include <cstddef>
#include <cstdint>
#include <string>

#include "read_and_build.h"
#include "rotorbeam/mbs/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rotorbeam::ReadAndBuild(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rotorbeam::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
