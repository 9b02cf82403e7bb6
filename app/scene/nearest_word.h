// The nearest of a set of words to a misspelt one, for every "did you mean" message: scene keys and
// enum values, unit symbols, commands and options.
#pragma once

#include <string>
#include <vector>

namespace saw {

// The candidate closest to word by edit distance, allowing about one typo per three letters (at least
// two): "teth" -> "teeth", "rnu" -> "run". Empty when none is that close.
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace saw
