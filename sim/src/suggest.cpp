#include "sim/suggest.h"

#include <algorithm>

namespace lmsim {

size_t edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment distance, three rows.
  std::vector<size_t> prev2(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    prev2.swap(prev);
    prev.swap(cur);
  }
  return prev[b.size()];
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  const size_t limit = word.size() <= 4 ? 1 : (word.size() <= 8 ? 2 : 3);
  std::string best;
  size_t best_d = limit + 1;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (!best.empty() || word.empty()) return best;
  // No typo close enough: a name the word is a whole part of ("offset" ->
  // "offset_cm", "width" -> "line_width_cm"), if just one is.
  std::string part;
  for (const std::string& c : candidates) {
    for (size_t at = c.find(word); at != std::string::npos; at = c.find(word, at + 1)) {
      const size_t end = at + word.size();
      if ((at == 0 || c[at - 1] == '_') && (end == c.size() || c[end] == '_')) {
        if (!part.empty() && part != c) return "";
        part = c;
      }
    }
  }
  return part;
}

}  // namespace lmsim
