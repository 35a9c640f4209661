#pragma once

#include "study_runner.hpp"

#include <functional>
#include <string>
#include <vector>

namespace flockxr::study {

/// One row of the sensitivity table: a change to the paper's scene, its parameters or the
/// operator model, the same in both conditions.
struct Variant {
  std::string name;  ///< short, e.g. "rho_usr 3.5"
  std::string what;  ///< what changed and why it is asked
  std::function<void(sim::Scenario&, sim::PlanFollowingOperatorConfig&, bool& map_from_first_drone_only)> apply;
};

/// The rows: the reference, the operator's lead and leash, the pull gain, rho_usr (with the
/// paper's product rho_usr x |F_usr|), F_s, the gap's width, the paper's force scale (a pull
/// of ~0.4 N alone, and every force of the loop scaled down together) and the paper's
/// perception (the map of drone A_0 only).
std::vector<Variant> paper_variants();

/// The jobs of every variant on `scenario` (the paper's scene): both conditions x `seeds`.
std::vector<Job> sensitivity_jobs(const sim::Scenario& scenario, const std::vector<Variant>& variants, unsigned seeds);

/// Writes DIR/sensitivity.md and DIR/sensitivity.csv (per variant and condition: reached,
/// collisions, the Table II means, how often the team went round a column) and
/// DIR/sensitivity_runs.csv. Returns an empty string or why a file could not be written.
std::string write_sensitivity_report(const std::string& dir, const std::vector<Variant>& variants,
                                     const std::vector<RunResult>& runs, const std::string& command);

}  // namespace flockxr::study
