#include "session/core/display_name.hpp"

#include <doctest/doctest.h>

using namespace flockxr::session;

TEST_CASE("control characters, invisible marks and invalid UTF-8 are stripped from names") {
  CHECK(clean_name("ali\x1b[31mce") == "ali[31mce");
  CHECK(clean_name("  bob\n\t ") == "bob");
  CHECK(clean_name("eve\x7f") == "eve");
  CHECK(clean_name("\xc2\x85mallory") == "mallory");                 // C1 NEL
  CHECK(clean_name("ali\xe2\x80\x8b" "ce") == "alice");               // zero-width space
  CHECK(clean_name("\xe2\x80\xae" "ecila") == "ecila");               // right-to-left override
  CHECK(clean_name("z\xff\xfe" "oe") == "zoe");                       // invalid bytes
  CHECK(clean_name("\xc0\xaf" "x") == "x");                           // an overlong '/'
  CHECK(clean_name("Jos\xc3\xa9 \xe5\xbc\xa0") == "Jos\xc3\xa9 \xe5\xbc\xa0");  // letters stay
  CHECK(clean_name("\x01\x02 ").empty());
}

TEST_CASE("names are bounded in characters, never cut inside one") {
  const std::string long_ascii(100, 'a');
  CHECK(clean_name(long_ascii) == std::string(kMaxNameChars, 'a'));
  std::string accents;
  for (int i = 0; i < 40; ++i) accents += "\xc3\xa9";  // é, two bytes each
  const auto cut = clean_name(accents);
  CHECK(cut.size() == 2 * kMaxNameChars);
  CHECK(clean_name("abcdef", 3) == "abc");
}

TEST_CASE("a second alice becomes alice (2), a third alice (3), whatever the case") {
  std::vector<std::string> taken;
  taken.push_back(unique_name("alice", taken));
  taken.push_back(unique_name("alice", taken));
  taken.push_back(unique_name("ALICE", taken));
  CHECK(taken == std::vector<std::string>{"alice", "alice (2)", "ALICE (3)"});
  CHECK(unique_name("alice (2)", taken) == "alice (2) (2)");
  CHECK(unique_name("bob", taken) == "bob");
}

TEST_CASE("a suffixed name stays within the bound") {
  const std::string full(kMaxNameChars, 'x');
  const auto second = unique_name(full, {full});
  CHECK(second.size() == kMaxNameChars);
  CHECK(second == std::string(kMaxNameChars - 4, 'x') + " (2)");
}
