#pragma once

#include "mission.hpp"
#include "sample_selection.hpp"
#include "sim/scenario/scenario.hpp"

#include <vector>

namespace flockxr::experiment {

/// The experiment's run log of samples seen over the wire, built as client::RunRecorder builds
/// its own (which it does not expose): time from the first sample, distances to the scenario's
/// true obstacle surfaces and between drones [m], the reference p_r set to the barycentre
/// (the plan's reference is not on the wire), the goal reached at the first sample within
/// the goal tolerance (nothing after it kept), the condition from the scenario's rho_usr. What
/// write_trace and write_plots draw.
RunLog wire_run_log(const sim::Scenario& scenario, const std::vector<WireSample>& samples);

}  // namespace flockxr::experiment
