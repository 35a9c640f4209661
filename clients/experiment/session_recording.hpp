#pragma once

// A recording of a FlockXR session (flockxr-server --record DIR), opened for analysis: its
// scenario attachment and, in the order the session acted, the messages the sample selection
// reads (control status, team state, user_target commands).

#include "common/core/result.hpp"
#include "mcap/reader.hpp"
#include "sample_selection.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace flockxr::experiment {

/// An open session recording. Not thread-safe (reading fills the reader's chunk cache).
class SessionRecording {
 public:
  /// Opens `path`. Errors name the file and say what to do: a missing file (kNotFound); a file
  /// that is not MCAP; a recording that was never closed (the server killed, or still
  /// recording it): run `flockxr-server --recover FILE`; an MCAP file without the flatbuffers
  /// channel /flockxr/team_state (not a FlockXR session recording).
  static Result<SessionRecording> open(const std::string& path);

  /// The attachment "scenario.yaml" (the session's scenario, its base chain merged in); none
  /// when the recording has no such attachment.
  const std::optional<std::string>& scenario_yaml() const { return scenario_yaml_; }

  /// Calls `visit` with every ControlStatus, TeamState and user_target command, decoded, in
  /// the file's order (the order the session acted in: its frames and commands are queued
  /// and written in that order), until `visit` returns false. Error at a message that does not
  /// decode (naming its topic and sequence number).
  Result<void> for_each_event(const std::function<bool(const RecordedEvent&)>& visit);

  /// Messages on the team state channel [count].
  std::size_t team_state_messages() const;
  const std::string& path() const { return path_; }

 private:
  SessionRecording(std::string path, std::unique_ptr<mcap::Reader> reader, std::optional<std::string> scenario_yaml);

  std::string path_;
  std::unique_ptr<mcap::Reader> reader_;
  std::optional<std::string> scenario_yaml_;
};

/// The name of the scenario attachment of a recording.
inline constexpr const char* kScenarioAttachment = "scenario.yaml";

}  // namespace flockxr::experiment
