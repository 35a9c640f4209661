#include "sim/scenario/scenario_base.hpp"

#include "sim/scenario/yaml_section.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace flockxr::sim {
namespace {

using config::ConfigError;
using config::Section;

bool holds(const YAML::Node& tree, const YAML::Node& node) {
  if (tree.is(node)) return true;
  if (tree.IsMap()) {
    for (const auto& kv : tree)
      if (kv.first.is(node) || holds(kv.second, node)) return true;
  } else if (tree.IsSequence()) {
    for (const auto& item : tree)
      if (holds(item, node)) return true;
  }
  return false;
}

/// The id a drone entry goes by: its `id`, or drone<i> as the loader names it.
std::string drone_id(const YAML::Node& drone, std::size_t index) {
  if (drone.IsMap()) {
    const YAML::Node& d = drone;
    if (const YAML::Node id = d["id"]; id && id.IsScalar()) return id.Scalar();
  }
  return "drone" + std::to_string(index);
}

/// The base's drones with the deriving file's entries merged in by id, new ids appended.
YAML::Node merge_drones(const YAML::Node& base, const YAML::Node& over) {
  YAML::Node merged(YAML::NodeType::Sequence);
  std::vector<bool> used(over.size(), false);
  for (std::size_t i = 0; i < over.size(); ++i) {
    Section entry(over[i], "drones[" + std::to_string(i) + "]");
    entry.require("id");
  }
  for (std::size_t b = 0; b < base.size(); ++b) {
    const std::string id = drone_id(base[b], b);
    YAML::Node drone = base[b];
    for (std::size_t i = 0; i < over.size(); ++i) {
      if (used[i] || drone_id(over[i], i) != id) continue;
      drone = merge_over(base[b], over[i]);
      used[i] = true;
      break;
    }
    merged.push_back(drone);
  }
  for (std::size_t i = 0; i < over.size(); ++i)
    if (!used[i]) merged.push_back(over[i]);
  return merged;
}

YAML::Node merge_level(const YAML::Node& base, YAML::Node over, bool root) {
  if (!base.IsMap() || !over.IsMap()) return over;
  for (const auto& kv : base) {
    const std::string key = kv.first.as<std::string>();
    if (root && key == "base") continue;  // the base's own base is already merged in
    const YAML::Node& const_over = over;  // const lookup: never inserts the key
    YAML::Node mine = const_over[key];
    if (!mine) {
      over[key] = kv.second;
    } else if (root && key == "drones" && kv.second.IsSequence() && mine.IsSequence()) {
      over[key] = merge_drones(kv.second, mine);
    } else if (kv.second.IsMap() && mine.IsMap()) {
      merge_level(kv.second, mine, false);
    }
  }
  return over;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node load_chain(const std::string& text, const std::string& origin, std::vector<std::string>& seen,
                      std::vector<std::pair<std::string, YAML::Node>>& layers) {
  YAML::Node own = YAML::Load(text);
  YAML::Node root = own;
  if (own.IsMap() && static_cast<const YAML::Node&>(own)["base"]) {
    // Errors about this file's `base:` key name this file.
    std::filesystem::path path;
    std::string base_text;
    try {
      Section s(own, "");
      std::string name;
      s.read("base", name);
      if (name.empty()) s.fail("base", "expected a file name");
      path = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name)
                                                       : std::filesystem::path(origin).parent_path() / name;
      std::error_code ec;
      const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end())
        s.fail("base", "'" + path.string() + "' is already in this chain of bases (a cycle)");
      if (static_cast<int>(seen.size()) > kMaxBaseDepth)
        s.fail("base", "bases nest more than " + std::to_string(kMaxBaseDepth) + " deep");
      base_text = read_file(path);
      // The error_code overload: a name the file system refuses (too long, ...) is a file that
      // cannot be opened, never an exception that ends the program.
      std::error_code regular_ec;
      if (base_text.empty() && !std::filesystem::is_regular_file(path, regular_ec))
        s.fail("base", "'" + path.string() + "' cannot be opened");
      seen.push_back(canonical);
    } catch (const ConfigError& e) {
      throw ConfigError(origin + ": " + e.what());
    }
    YAML::Node base;
    try {
      base = load_chain(base_text, path.string(), seen, layers);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path.string() + ": " + e.what());
    }
    try {
      root = merge_level(base, own, true);
    } catch (const ConfigError& e) {
      throw ConfigError(origin + ": " + e.what());  // about this file's drones
    }
  }
  layers.emplace_back(origin, own);
  return root;
}

}  // namespace

YAML::Node merge_over(const YAML::Node& base, YAML::Node over) { return merge_level(base, std::move(over), false); }

LayeredDocument load_layers(const std::string& text, const std::string& origin) {
  LayeredDocument doc;
  std::error_code ec;
  std::vector<std::string> seen{std::filesystem::weakly_canonical(origin, ec).string()};
  doc.root = load_chain(text, origin, seen, doc.layers);
  return doc;
}

std::string LayeredDocument::origin_of(const YAML::Node& node) const {
  if (layers.empty()) return {};
  // The deepest base first: a deriving file's tree also holds the base nodes merged into it.
  for (const auto& [file, tree] : layers)
    if (holds(tree, node)) return file;
  return layers.back().first;
}

}  // namespace flockxr::sim
