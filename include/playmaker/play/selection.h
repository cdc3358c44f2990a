#pragma once
// Play selection (the seed paper, section 3.4; play-language-facts.md §1.9, CMDragons
// PlayBook::select): the plays whose APPLICABLE condition holds form the candidate list, and one
// is drawn with probability proportional to its weight (roulette wheel) from a seeded Rng, so a
// seeded match repeats its choices exactly.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playmaker/core/random.h"
#include "playmaker/play/ast.h"

namespace playmaker::play {

struct SelectionCandidate {
  std::size_t entry = 0;  // index into the playbook's entries (and the weight vector)
  double weight = 0.0;
  double probability = 0.0;  // weight / sum of the candidates' weights
  bool operator==(const SelectionCandidate&) const = default;
};

struct Selection {
  std::optional<std::size_t> chosen;  // the entry drawn; none when no candidate has weight > 0
  double probability = 0.0;           // the chosen one's probability (Pr in the normalised rule)
  std::vector<SelectionCandidate> candidates;  // the applicable plays, in playbook order
};

// Draws among the entries i with applicable[i] != 0 with probability weights[i] / total. Exactly
// one rng.uniform() is consumed when there is a choice to make (none otherwise). Weights that are
// not finite or not > 0 count as 0. `applicable` and `weights` have one element per entry.
[[nodiscard]] Selection select_play(std::span<const double> weights,
                                    std::span<const std::uint8_t> applicable, Rng& rng);

// "o2_shoot1 (p=0.250) from [o2_shoot1 w=1 p=0.250, ...]", for the selection log.
[[nodiscard]] std::string describe(const Selection& selection, const Playbook& playbook);

}  // namespace playmaker::play
