#pragma once

// A scenario file that derives from another: `base: <file>` at the top level names the file it
// starts from (a path relative to the deriving file's directory; a base may have its own
// base, a cycle or a chain deeper than kMaxBaseDepth is an error). The deriving file's keys
// are laid over the base's:
//   - mappings merge key by key, recursively (`planner: {rho_usr: 0}` changes one key);
//   - any other value, lists included, replaces the base's (`world: {boxes: [...]}` replaces
//     every box; `key: ~` puts the key back to its default);
//   - except `drones`: its entries are matched to the base's drones by `id` (a base drone
//     without one is drone<i>), a matching entry merges into that drone
//     (`- {id: drone0, link: dds}` changes one key of one drone), one with a new id is
//     appended; every entry needs an id, and the base's drones keep their order.

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

namespace flockxr::sim {

/// How deep `base:` chains may go.
inline constexpr int kMaxBaseDepth = 8;

/// A scenario document with its `base:` chain merged in, and the files it came from.
struct LayeredDocument {
  YAML::Node root;
  /// Each file with its own tree, the deepest base first and the deriving file last.
  std::vector<std::pair<std::string, YAML::Node>> layers;

  /// The file that holds `node` (the deriving file when no layer does, e.g. a merged list).
  std::string origin_of(const YAML::Node& node) const;
};

/// Parses `text` (named `origin`: a path whose directory resolves `base:`, or a label, then
/// relative to the working directory) and merges its bases. Throws config::ConfigError with
/// the key path and line (a base that cannot be read, a cycle, a drone without an id) or
/// YAML::Exception (malformed YAML).
LayeredDocument load_layers(const std::string& text, const std::string& origin);

/// Lays `over` on `base` by the rules above; `over` is changed and returned, `base` is not.
YAML::Node merge_over(const YAML::Node& base, YAML::Node over);

}  // namespace flockxr::sim
