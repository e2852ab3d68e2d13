// "Did you mean ...?": the closest of some names to a word a user typed, for
// messages about unknown commands, options and keys.
//
//   std::string s = lmsim::closest("line_widht_cm", {"name", "line_width_cm"});   // "line_width_cm"
//   std::string none = lmsim::closest("frobnicate", {"run", "tune"});             // "": nothing close
#pragma once
#include <string>
#include <vector>

namespace lmsim {

// Edit distance (insertions, deletions, substitutions, swaps of neighbours).
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to word if it is close enough to be a typo (at most 1
// edit for words of up to 4 letters, 2 up to 8, 3 beyond); else the one name
// the word is a whole '_'-separated part of ("offset" -> "offset_cm"); else "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lmsim
