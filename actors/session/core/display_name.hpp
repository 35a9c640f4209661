#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::session {

/// The longest display name a session keeps, in characters (Unicode code points).
inline constexpr std::size_t kMaxNameChars = 32;

/// A display name fit to show others: invalid UTF-8 and control characters (C0, DEL, C1, the
/// bidirectional marks, overrides and isolates that reorder what follows, and the zero-width
/// characters that make two names look alike) removed, spaces
/// at either end trimmed, at most `max_chars` code points. May return an empty string.
std::string clean_name(std::string_view raw, std::size_t max_chars = kMaxNameChars);

/// `wanted` if no name in `taken` equals it (ignoring ASCII case), else the first free
/// "wanted (2)", "wanted (3)", ...; the result stays within `max_chars` code points, the suffix
/// cutting into `wanted` when needed. Names are labels: the member id stays the identity.
std::string unique_name(const std::string& wanted, const std::vector<std::string>& taken,
                        std::size_t max_chars = kMaxNameChars);

}  // namespace flockxr::session
