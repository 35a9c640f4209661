#pragma once

// A YAML mapping reader that knows its path for error messages and refuses keys nobody read
// (yaml-cpp). Shared by the scenario and the server configuration.

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flockxr::config {

/// Thrown inside the parsers only; turned into an error string at their edge.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
  ConfigError(const std::string& what, YAML::Node at) : std::runtime_error(what), node(std::move(at)) {}
  /// The node the error is about (undefined when none), so that a document merged from
  /// several files can name the file that holds it.
  YAML::Node node;
};

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// What an unknown `key` is told: "is not a known key (did you mean K?); expected one of: A, B",
/// with the nearest of `known` (fewest edits) when it is close (one starts with the other, or
/// at most two or a third of its letters differ, and not all of the shorter's) and every key
/// of `known` in order.
inline std::string unknown_key_message(const std::string& key, const std::set<std::string>& known) {
  std::string message = "is not a known key";
  if (known.empty()) return message + "; this mapping takes no keys";
  const std::string* nearest = nullptr;
  std::size_t best = 0;
  for (const auto& k : known)
    if (const std::size_t d = edit_distance(key, k); !nearest || d < best) {
      nearest = &k;
      best = d;
    }
  const bool prefix = key.size() >= 3 && (nearest->rfind(key, 0) == 0 || key.rfind(*nearest, 0) == 0);
  const bool close = best <= std::max<std::size_t>(2, nearest->size() / 3) && best < std::min(key.size(), nearest->size());
  if (prefix || close) message += " (did you mean " + *nearest + "?)";
  message += "; expected one of: ";
  bool first = true;
  for (const auto& k : known) {
    message += (first ? "" : ", ") + k;
    first = false;
  }
  return message;
}

/// A mapping node that knows its path for messages and refuses keys nobody read.
class Section {
 public:
  Section(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail("", "expected a mapping");
  }
  ~Section() = default;


  void read(const std::string& key, double& out) {
    if (const auto n = get(key)) {
      try {
        out = n.as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "expected a number");
      }
      if (!std::isfinite(out)) fail(key, "must be finite");
    }
  }
  void read(const std::string& key, int& out) {
    if (const auto n = get(key)) {
      try {
        out = n.as<int>();
      } catch (const YAML::Exception&) {
        fail(key, "expected an integer");
      }
    }
  }
  void read(const std::string& key, std::size_t& out) {
    int v = static_cast<int>(out);
    read(key, v);
    if (v < 0) fail(key, "must be >= 0");
    out = static_cast<std::size_t>(v);
  }
  void read(const std::string& key, bool& out) {
    if (const auto n = get(key)) {
      try {
        out = n.as<bool>();
      } catch (const YAML::Exception&) {
        fail(key, "expected true or false");
      }
    }
  }
  void read(const std::string& key, std::string& out) {
    if (const auto n = get(key)) {
      try {
        out = n.as<std::string>();
      } catch (const YAML::Exception&) {
        fail(key, "expected a string");
      }
    }
  }
  void read(const std::string& key, Eigen::Vector3d& out) { out = vector_at(get(key), key, 3, out); }
  void read(const std::string& key, Eigen::Vector2d& out) {
    const Eigen::Vector3d v = vector_at(get(key), key, 2, Eigen::Vector3d(out.x(), out.y(), 0.0));
    out = v.head<2>();
  }
  /// A required key.
  YAML::Node require(const std::string& key) {
    const auto n = get(key);
    if (!n) fail(key, "is required");
    return n;
  }
  /// The value at `key`, or an undefined node (false in a condition) when it is absent or
  /// null (`key: ~`, which puts a key a base file set back to its default).
  YAML::Node get(const std::string& key) {
    read_.insert(key);
    if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node_;  // const lookup: never inserts the key
    const YAML::Node value = map[key];
    return value && value.IsNull() ? YAML::Node(YAML::NodeType::Undefined) : value;
  }
  /// Calls f(Section) for each element of the list at `key` (absent: nothing); anything but
  /// a list is an error.
  template <typename F>
  void for_each(const std::string& key, F&& f) {
    const auto list = get(key);
    if (!list) return;
    if (!list.IsSequence()) fail(key, "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      Section item(list[i], child(key + "[" + std::to_string(i) + "]"));
      f(item);
      item.finish();
    }
  }
  /// Every key present was read; the first that was not is an error that lists the keys this
  /// section read (its valid keys, once every read is done) and the nearest of them.
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!read_.count(k)) fail(k, unknown_key_message(k, read_));
    }
  }
  /// Throws the error `what` about `key` (empty: the section itself) with its path and the
  /// line of the key's value (or of the section when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    YAML::Node at = node_;
    if (!key.empty() && node_ && node_.IsMap()) {
      const YAML::Node& map = node_;  // const lookup: never inserts the key
      if (const YAML::Node value = map[key]) at = value;
    }
    std::ostringstream s;
    s << (path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key)) << ": " << what;
    if (at && at.Mark().line >= 0) s << " (line " << at.Mark().line + 1 << ")";
    throw ConfigError(s.str(), at);
  }
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  Eigen::Vector3d vector_at(const YAML::Node& n, const std::string& key, int size, Eigen::Vector3d fallback) const {
    if (!n) return fallback;
    if (!n.IsSequence() || static_cast<int>(n.size()) != size) fail(key, "expected a list of " + std::to_string(size) + " numbers");
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int i = 0; i < size; ++i) {
      try {
        v[i] = n[static_cast<std::size_t>(i)].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "expected numbers");
      }
      if (!std::isfinite(v[i])) fail(key, "must be finite");
    }
    return v;
  }

  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

/// Fails unless `v` > 0.
inline void require_positive(Section& s, const std::string& key, double v) {
  if (!(v > 0.0)) s.fail(key, "must be > 0");
}

}  // namespace flockxr::config
