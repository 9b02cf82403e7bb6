#include "app/scene/nearest_word.h"

#include <algorithm>

#include "app/scene/units.h"

namespace saw {

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int bestDistance = std::max(2, static_cast<int>(word.size()) / 3) + 1;
  for (const auto& c : candidates) {
    const int d = editDistance(word, c);
    if (d < bestDistance) bestDistance = d, best = c;
  }
  return best;
}

}  // namespace saw
