#include "session/core/display_name.hpp"

#include <algorithm>
#include <cstdint>

namespace flockxr::session {
namespace {

/// One decoded UTF-8 sequence: its code point and length in bytes; length 0 when invalid.
struct CodePoint {
  char32_t value = 0;
  std::size_t bytes = 0;
};

CodePoint decode(std::string_view s, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(s[at + i]); };
  const std::uint8_t b0 = byte(0);
  std::size_t n = b0 < 0x80 ? 1 : (b0 >> 5) == 0x6 ? 2 : (b0 >> 4) == 0xE ? 3 : (b0 >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || at + n > s.size()) return {};
  char32_t cp = n == 1 ? b0 : n == 2 ? (b0 & 0x1F) : n == 3 ? (b0 & 0x0F) : (b0 & 0x07);
  for (std::size_t i = 1; i < n; ++i) {
    if ((byte(i) & 0xC0) != 0x80) return {};
    cp = (cp << 6) | (byte(i) & 0x3F);
  }
  static constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return {};  // overlong, beyond, surrogate
  return {cp, n};
}

bool is_control(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) ||
         (c >= 0x200B && c <= 0x200F) || c == 0x2060 || c == 0xFEFF || c == 0x061C;
}

std::size_t count_chars(std::string_view s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// The first `max_chars` code points of valid UTF-8 `s`.
std::string first_chars(const std::string& s, std::size_t max_chars) {
  std::size_t chars = 0, i = 0;
  for (; i < s.size(); ++i)
    if ((s[i] & 0xC0) != 0x80 && chars++ == max_chars) break;
  return s.substr(0, i);
}

std::string trim(std::string s) {
  const auto space = [](char c) { return c == ' '; };
  while (!s.empty() && space(s.back())) s.pop_back();
  const auto first = std::find_if_not(s.begin(), s.end(), space);
  return std::string(first, s.end());
}

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
           return lower(x) == lower(y);
         });
}

}  // namespace

std::string clean_name(std::string_view raw, std::size_t max_chars) {
  std::string out;
  for (std::size_t at = 0; at < raw.size();) {
    const CodePoint cp = decode(raw, at);
    if (cp.bytes == 0) {  // an invalid byte: dropped alone, the rest is read on
      ++at;
      continue;
    }
    if (!is_control(cp.value)) out.append(raw.substr(at, cp.bytes));
    at += cp.bytes;
  }
  return trim(first_chars(trim(std::move(out)), max_chars));
}

std::string unique_name(const std::string& wanted, const std::vector<std::string>& taken, std::size_t max_chars) {
  const auto free = [&](const std::string& name) {
    return std::none_of(taken.begin(), taken.end(), [&](const std::string& t) { return same_ignoring_case(t, name); });
  };
  if (free(wanted)) return wanted;
  for (std::size_t n = 2;; ++n) {
    const std::string suffix = " (" + std::to_string(n) + ")";
    const std::size_t room = max_chars > suffix.size() ? max_chars - suffix.size() : 0;
    const std::string candidate = trim(first_chars(wanted, std::min(room, count_chars(wanted)))) + suffix;
    if (free(candidate)) return candidate;
  }
}

}  // namespace flockxr::session
