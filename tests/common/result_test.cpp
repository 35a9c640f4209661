// The one error type: Result<T> holds a value or an Error, Result<void> success or an Error,
// and valid_or_throw turns a failed validate() into the constructor's std::invalid_argument.
#include "common/core/result.hpp"
#include "map/core/map_config.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using flockxr::Error;
using flockxr::ErrorKind;
using flockxr::Result;

namespace {

Result<int> halve(int x) {
  if (x % 2 != 0) return flockxr::invalid_input(std::to_string(x) + " is odd");
  return x / 2;
}

}  // namespace

TEST_CASE("a Result holds its value or the error with its kind and reason") {
  const auto half = halve(8);
  REQUIRE(half.ok());
  CHECK(static_cast<bool>(half));
  CHECK(*half == 4);
  const auto odd = halve(7);
  REQUIRE_FALSE(odd.ok());
  CHECK(odd.error().kind == ErrorKind::kInvalidInput);
  CHECK(odd.error().reason == "7 is odd");
  CHECK(odd.error().with_context("halve: ").reason == "halve: 7 is odd");
  CHECK(odd.error().with_context("halve: ").kind == ErrorKind::kInvalidInput);
}

TEST_CASE("a Result of void is success unless it was made from an error") {
  const Result<void> fine;
  CHECK(fine.ok());
  const Result<void> refused = Error{ErrorKind::kRefused, "closed"};
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().kind == ErrorKind::kRefused);
  CHECK(refused.error().reason == "closed");
}

TEST_CASE("valid_or_throw passes a valid configuration and throws the reason of validate for another") {
  flockxr::map::MapConfig config;
  CHECK(&flockxr::valid_or_throw(config) == &config);
  config.journal_capacity = 0;
  CHECK_FALSE(flockxr::map::validate(config).ok());
  CHECK_THROWS_WITH_AS(flockxr::valid_or_throw(config), "journal_capacity must be > 0", std::invalid_argument);
}
