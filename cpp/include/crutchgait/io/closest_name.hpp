// "Did you mean ...?": the valid name closest to a mistyped one, for error messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace crutchgait::io {

/// Levenshtein distance (insertions, deletions, substitutions).
std::size_t editDistance(const std::string& a, const std::string& b);

/// The candidate closest to `given`, if it is within max(2, |given| / 3) edits (a plausible typo).
std::optional<std::string> closestName(const std::string& given, const std::vector<std::string>& candidates);

}  // namespace crutchgait::io
