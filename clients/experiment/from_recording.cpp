#include "from_recording.hpp"

#include "report.hpp"
#include "run_recorder.hpp"
#include "sample_selection.hpp"
#include "session_recording.hpp"
#include "sim/scenario/scenario.hpp"
#include "wire_run_log.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

namespace flockxr::experiment {
namespace {

/// The scenario the session ran: the recording's attachment, else the file given.
Result<sim::Scenario> scenario_of(const SessionRecording& recording, const FromRecordingOptions& options,
                                  FromRecordingReport& report) {
  if (recording.scenario_yaml()) {
    auto loaded = sim::parse_scenario(*recording.scenario_yaml(), recording.path() + " (attachment " + kScenarioAttachment + ")");
    report.scenario_source = std::string("the recording's ") + kScenarioAttachment;
    report.scenario_path_ignored = options.scenario_path.has_value();
    return loaded;
  }
  if (options.scenario_path) {
    report.scenario_source = *options.scenario_path;
    return sim::load_scenario(*options.scenario_path);
  }
  return Error{ErrorKind::kNotFound, recording.path() + ": the recording has no " + kScenarioAttachment +
                                         " attachment: pass --scenario FILE, the scenario the session ran"};
}

/// The same metric values, NaN equal to NaN.
bool same_values(const Metrics& a, const Metrics& b) {
  const auto x = values(a), y = values(b);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i])))) return false;
  return true;
}

/// Why no sample was taken, in the recording's terms.
Error no_samples(const std::string& path, const SampleSelector& s) {
  std::string why = std::to_string(s.team_states()) + " team states recorded";
  if (!s.control_ever_held()) why += ", control never held";
  else if (s.held_team_states() == 0) why += ", none while control was held";
  else why += ", " + std::to_string(s.held_team_states()) + " while control was held, none with drones";
  return invalid_input(path + ": no team state while anyone held control (" + why + "): nothing to measure");
}

}  // namespace

Result<FromRecordingReport> analyse_recording(const FromRecordingOptions& options) {
  auto recording = SessionRecording::open(options.recording);
  if (!recording) return recording.error();
  FromRecordingReport report;
  auto scenario = scenario_of(*recording, options, report);
  if (!scenario) return scenario.error();

  SampleSelector selector(scenario->goal, scenario->loop.goal_tolerance_m);
  std::vector<WireSample> samples;
  client::RunRecorder run(*scenario);
  auto read = recording->for_each_event([&](const RecordedEvent& event) {
    if (auto s = selector.feed(event)) {
      run.add(s->time_s, s->drones, s->p_bar, s->p_c, s->marker, s->user_force_n);
      samples.push_back(std::move(*s));
    }
    return !selector.reached_goal();
  });
  if (!read) return read.error();
  if (run.samples() == 0) return no_samples(options.recording, selector);

  // The trace and the plots need the run log, which RunRecorder keeps to itself: build it the
  // same way and make sure it is the same run.
  const RunLog log = wire_run_log(*scenario, samples);
  if (log.samples.size() != run.samples() || !same_values(compute_metrics(log), run.metrics()))
    return invalid_input("internal: the trace's run log and RunRecorder's disagree (" + std::to_string(log.samples.size()) +
                         " and " + std::to_string(run.samples()) + " samples); wire_run_log.cpp must follow run_recorder.cpp");

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return io_error("cannot create " + options.out_dir + ": " + ec.message());
  const std::string& dir = options.out_dir;
  if (auto written = run.write_csv(dir + "/table.csv"); !written) return written.error();
  if (auto written = write_trace(dir + "/trace.csv", log); !written) return written.error();
  const RunLog none;
  const bool shared = log.condition == Condition::kShared;
  if (auto written = write_plots(dir, *scenario, shared ? none : log, shared ? log : none); !written) return written.error();

  report.condition = log.condition;
  report.team_states = recording->team_state_messages();
  report.held_team_states = selector.held_team_states();
  report.samples = run.samples();
  report.reached_goal = run.reached_goal();
  report.metrics = run.metrics();
  report.files = {"table.csv", "trace.csv", "trajectories.svg", "obstacle_distance.svg", "inter_agent_distance.svg"};
  return report;
}

}  // namespace flockxr::experiment
