// libFuzzer target: the scenario loader (actors/sim/scenario), YAML text to a Scenario or an
// error that names the key; an error always has a reason.
#include "sim/scenario/scenario.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = flockxr::sim::parse_scenario(text, "fuzz.yaml");
  if (!result.ok() && result.error().reason.empty()) std::abort();  // an error always says why
  return 0;
}
