#pragma once

// The one error convention of FlockXR beside constructor exceptions: a function that can fail
// for a reason a person must read returns Result<T>, a value or an Error (a code and a reason).

#include <cassert>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace flockxr {

/// What kind of failure an Error is, for callers that react differently to each.
enum class ErrorKind {
  kInvalidInput,  ///< the input (a file's content, a message, an argument) is malformed or out of range
  kNotFound,      ///< what was named does not exist
  kIo,            ///< the file system or a device refused (open, write, disk full)
  kRefused,       ///< allowed input that policy refuses (a role, a token, a state)
  kUnsupported,   ///< valid but not handled by this build (a compression, a version)
};

/// Why something failed: its kind and a reason a person can read ("out.mcap: No space left on device").
struct Error {
  ErrorKind kind = ErrorKind::kInvalidInput;
  std::string reason;

  /// The same error with `context` in front ("recording 'paper': " + reason).
  Error with_context(const std::string& context) const { return {kind, context + reason}; }
};

/// A T or the Error that prevented it. Converts from either; test it before taking the value.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor): returned as `return value;`
  Result(Error error) : value_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return value_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { assert(ok()); return std::get<0>(value_); }
  const T& value() const& { assert(ok()); return std::get<0>(value_); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(value_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { assert(!ok()); return std::get<1>(value_); }

 private:
  std::variant<T, Error> value_;
};

/// Success without a value, or the Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { assert(!ok_); return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

/// Shorthands for the common kinds.
inline Error invalid_input(std::string reason) { return {ErrorKind::kInvalidInput, std::move(reason)}; }
inline Error io_error(std::string reason) { return {ErrorKind::kIo, std::move(reason)}; }

/// `value` when `validate(value)` (found by argument-dependent lookup, `Result<void>`) succeeds;
/// otherwise throws std::invalid_argument with the reason: for constructors whose invariant is
/// a valid configuration (`config_(valid_or_throw(config))`).
template <class T>
const T& valid_or_throw(const T& value) {
  if (const Result<void> valid = validate(value); !valid) throw std::invalid_argument(valid.error().reason);
  return value;
}

}  // namespace flockxr
