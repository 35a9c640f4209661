#pragma once

#include "common/core/result.hpp"
#include "metrics.hpp"
#include "mission.hpp"
#include "sim/scenario/scenario.hpp"

#include <string>
#include <vector>

namespace flockxr::experiment {

/// Writes DIR/table.csv (header metric,baseline,shared; means over seeds), DIR/table.md (the
/// paper's Table II beside ours, mean +- std over seeds) and DIR/runs.csv (every run).
/// Fails (kIo) with the file that could not be written.
Result<void> write_tables(const std::string& dir, const std::vector<Metrics>& baseline,
                         const std::vector<Metrics>& shared);

/// Writes one run's samples as CSV (barycentre, reference p_r, migration point p_c, marker,
/// |F_usr|, the closest drone-obstacle and drone-drone distances, each drone's position) to
/// `path`; fails (kIo) when it cannot be written.
Result<void> write_trace(const std::string& path, const RunLog& log);

/// Writes the Fig. 4 plots of one run per condition: trajectories.svg (coloured by |F_usr|),
/// obstacle_distance.svg and inter_agent_distance.svg, each with a baseline and a shared panel;
/// fails (kIo) with the file that could not be written.
Result<void> write_plots(const std::string& dir, const sim::Scenario& scenario, const RunLog& baseline,
                         const RunLog& shared);

}  // namespace flockxr::experiment
