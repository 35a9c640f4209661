// libFuzzer target: the scenario loader (actors/sim/scenario), YAML text to a Scenario or an
// error that names the key. Any input must give one of the two, never both or neither.
#include "sim/scenario/scenario.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = flockxr::sim::parse_scenario(text, "fuzz.yaml");
  if (result.scenario.has_value() == !result.error.empty()) std::abort();
  return 0;
}
