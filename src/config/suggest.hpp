#pragma once
// "Did you mean": the nearest of some names to a mistyped one, by edit distance.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gs::config {

// Levenshtein distance between a and b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// Index of the candidate nearest to word, if within max_distance edits (the first wins ties).
std::optional<std::size_t> closest(std::string_view word, const std::vector<std::string>& candidates,
                                   std::size_t max_distance = 3);

}  // namespace gs::config
