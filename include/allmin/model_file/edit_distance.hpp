// Case-insensitive Levenshtein distance and the "did you mean ...?" hints built on it, for
// misspelt keys and object names (model files, scenario files, command-line arguments, Python).
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace allmin {

inline size_t edit_distance_nocase(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A name's family: the part before its first '_' (`LSF` of `LSF_r`, `EF` of `EF_l`, `dW` of
// `dW_des`), compared without case.
inline bool same_family(std::string_view a, std::string_view b) {
  const std::string_view fa = a.substr(0, a.find('_')), fb = b.substr(0, b.find('_'));
  return !fa.empty() && fa.size() == fb.size() && edit_distance_nocase(fa, fb) == 0;
}

// The candidates a misspelt `name` most likely means, best first among equals (in candidate
// order), at most `max_distance` edits away: a match but for case wins; then candidates of
// the same family as `name` (`LSF_r` -> `LSF`, two edits, before `SF_r`, one: a side suffix
// added to an unsided muscle is a likelier slip than a dropped letter of its abbreviation);
// then the fewest edits. Empty when none is close. Names above 200 characters get no hint (the
// distance is quadratic in the length).
inline std::vector<std::string> nearest_names(std::string_view name,
                                              const std::vector<std::string>& candidates,
                                              size_t max_distance = 2) {
  std::vector<std::string> best;
  if (name.size() > 200) return best;
  // Rank: (not a case-only match, not of the family, distance); lower is better.
  size_t best_rank[3] = {2, 2, max_distance + 1};
  for (const std::string& c : candidates) {
    const size_t d = edit_distance_nocase(name, c);
    if (d > max_distance) continue;
    const size_t rank[3] = {d == 0 ? 0u : 1u, same_family(name, c) ? 0u : 1u, d};
    if (std::lexicographical_compare(rank, rank + 3, best_rank, best_rank + 3)) {
      best.clear();
      std::copy(rank, rank + 3, best_rank);
    }
    if (std::equal(rank, rank + 3, best_rank)) best.push_back(c);
  }
  return best;
}

// The first of nearest_names, or "" when none is close.
inline std::string closest_name(std::string_view name, const std::vector<std::string>& candidates,
                                size_t max_distance = 2) {
  const std::vector<std::string> best = nearest_names(name, candidates, max_distance);
  return best.empty() ? std::string() : best.front();
}

// " (did you mean 'X'?)" for the closest candidate, or "" when none is close.
inline std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates,
                                size_t max_distance = 2) {
  const std::string best = closest_name(name, candidates, max_distance);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace allmin
