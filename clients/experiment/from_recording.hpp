#pragma once

// Table II, the per-sample trace and the Fig. 4 plots of one recorded session
// (`flockxr-experiment --from-recording FILE --out DIR`): the recording's team states while
// control was held until the goal (sample_selection.hpp), through the same RunRecorder as
// `flockxr-client --metrics` and the experiment's own report code.

#include "common/core/result.hpp"
#include "metrics.hpp"
#include "mission.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::experiment {

struct FromRecordingOptions {
  std::string recording;  ///< the MCAP file
  std::string out_dir;    ///< created if missing
  /// A scenario file for a recording without the scenario.yaml attachment; ignored when the
  /// recording has one (the scenario the session ran).
  std::optional<std::string> scenario_path;
};

/// What the analysis found and wrote.
struct FromRecordingReport {
  std::string scenario_source;   ///< "the recording's scenario.yaml" or the --scenario file
  bool scenario_path_ignored = false;  ///< a scenario file was given, the recording's own used
  Condition condition = Condition::kShared;  ///< from the scenario's rho_usr
  std::size_t team_states = 0;       ///< in the recording [count]
  std::size_t held_team_states = 0;  ///< of them, read while control was held, up to the goal [count]
  std::size_t samples = 0;           ///< taken (the run's samples, as --metrics counts them)
  bool reached_goal = false;
  Metrics metrics;
  std::vector<std::string> files;  ///< written, in DIR
};

/// Reads the recording and writes DIR/table.csv (metric,value rows, as flockxr-client
/// --metrics), DIR/trace.csv (every sample, as flockxr-experiment --trace writes a run) and the
/// Fig. 4 plots of the run (trajectories.svg, obstacle_distance.svg, inter_agent_distance.svg:
/// the run in its condition's panel, the other panel empty). Errors name the file and what to
/// do: not a recording, a recording cut short (`flockxr-server --recover FILE`), no scenario
/// attachment and no scenario file given, no team state while anyone held control.
Result<FromRecordingReport> analyse_recording(const FromRecordingOptions& options);

}  // namespace flockxr::experiment
