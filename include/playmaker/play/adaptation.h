#pragma once
// Playbook adaptation (the seed paper, section 4; play-language-facts.md §1.9): after a play ends,
// its weight is changed by its outcome, so that plays that work against this opponent are chosen
// more often.
//
// Two rules, chosen in config:
// - kCompetition, the RoboCup 2002 rule: w <- C_o * w, with C_succeeded 4, C_completed 4/3,
//   C_aborted 3/4, C_failed 1/4. The 2002 code computes the same thing in closed form
//   (w0 * 4^(S-F) * (4/3)^(C-A)).
// - kNormalized, the rule of the paper's Figure 1: on Succeeded w <- w * f / Pr, on Failed
//   w <- w * Pr / f, with f = 2 and Pr the probability with which the play was selected. Completed
//   and aborted outcomes are not part of that rule and leave the weight unchanged.
//
// Weights that keep their differences (PlayWeights; ours, the 2002 code had neither floor nor
// ceiling). Selection only ever compares the weights of plays applicable together: an offense
// play never competes with a defense play. So the weights are kept in groups, the plays seen
// applicable together at some selection (a union of the candidate sets, so that plays applicable
// in overlapping situations share one group), and each group is kept in range on its own:
// - Range: when a group's best weight leaves [min_weight, max_weight], every weight of that group
//   is multiplied by the same power of two, which brings the best into [1, 2). A power of two
//   multiplies exactly in floating point, so every ratio within the group, and so every selection
//   probability among its plays, is the same double as before: the selection probabilities are
//   exactly those of the unclamped rule. Each group remembers the power it was scaled by, so that
//   when two groups first meet in one candidate set they are brought to one scale first, as the
//   unclamped rule has them. (The weights file keeps the weights as scaled: ratios within a group
//   survive a restart, the scales between groups do not, and need not, since groups never meet.)
//   Over a long game the defense rises and the offense sinks, as CMDragons' weights did, but
//   they are different groups: neither pushes the other to a bound.
// - Floor: at a selection, a candidate whose weight is below min_relative_weight times the best
//   candidate's is raised to that. A play that failed often still has a small chance (about
//   min_relative_weight / (1 + min_relative_weight * (candidates - 1)), 0.01 % with two plays)
//   and can recover by its own outcomes; the floor is relative, so it cannot erase the
//   differences between plays that lie above it. This is the one change to the rule's
//   probabilities, and PlayWeights counts every time it acts (floored()).
// A non-finite or non-positive weight (which the rules cannot give, but a hand-edited file
// might) is replaced by the bound it is nearest.

#include <cstdint>
#include <span>
#include <vector>

#include "playmaker/core/config.h"
#include "playmaker/play/ast.h"

namespace playmaker::play {

enum class AdaptationRule { kCompetition, kNormalized };

struct AdaptationConfig {
  bool enabled = true;  // CMDragons PLAYBOOK_ADAPT_WEIGHTS = 1
  AdaptationRule rule = AdaptationRule::kCompetition;
  // kCompetition multipliers C_o (paper section 4, 2002 code).
  double c_succeeded = 4.0;
  double c_completed = 4.0 / 3.0;
  double c_aborted = 3.0 / 4.0;
  double c_failed = 1.0 / 4.0;
  // kNormalized: the factor f in w*f/Pr and w*Pr/f (the paper: 2).
  double normalized_factor = 2.0;
  // A selection probability below this is taken as this, so w*f/Pr stays finite.
  double min_probability = 1e-9;
  // The range of each group's best weight; a group whose best leaves it is rescaled by a power
  // of two (see the header comment). Not a clamp: no weight is ever held at these.
  double min_weight = 1e-4;
  double max_weight = 1e4;
  // The floor at selection, relative to the best candidate (see the header comment); 0: none.
  // It should catch only a play the rule has written off: in a 20-minute game of main.plb
  // against itself (seed 1) o_dribble_shoot scores 12 goals (x4 each) and o_shoot_support none,
  // and 1e-3 held o_shoot_support at the floor twice; with 1e-4 no play reaches it.
  double min_relative_weight = 1e-4;

  bool operator==(const AdaptationConfig&) const = default;
};

// Keys: enabled, rule (competition | normalized), c_succeeded, c_completed, c_aborted, c_failed,
// normalized_factor, min_probability, min_weight, max_weight, min_relative_weight.
void read(config::Node& node, AdaptationConfig& cfg);

// The new weight of a play that had `weight`, was selected with probability
// `selected_probability`, and ended with `outcome` (the rule alone, before any rescaling).
// Unchanged when adaptation is disabled.
[[nodiscard]] double adapted_weight(const AdaptationConfig& cfg, double weight,
                                    double selected_probability, Outcome outcome);

// A playbook's weights, one per entry, grouped and kept in range as the header describes.
// Copyable; a plain value.
class PlayWeights {
 public:
  PlayWeights() = default;
  // Each play starts in a group of its own. Non-finite or non-positive weights are replaced by
  // the nearer bound of `cfg`'s range.
  PlayWeights(const AdaptationConfig& cfg, std::vector<double> weights);

  [[nodiscard]] const std::vector<double>& values() const { return weights_; }
  [[nodiscard]] std::size_t size() const { return weights_.size(); }
  [[nodiscard]] double operator[](std::size_t i) const { return weights_[i]; }

  // Before a draw among the entries with applicable[i] != 0: their groups become one (at one
  // scale), a candidate below the floor is raised to it, and the group is brought into range.
  // Nothing when adaptation is disabled.
  void prepare_selection(const AdaptationConfig& cfg, std::span<const std::uint8_t> applicable);
  // adapted_weight on entry `index`, then its group brought into range.
  void adapt(const AdaptationConfig& cfg, std::size_t index, double selected_probability,
             Outcome outcome);
  // Sets one weight (a weights file read); sanitised as in the constructor.
  void set(const AdaptationConfig& cfg, std::size_t index, double weight);

  // Times entry i was raised to the floor at a selection.
  [[nodiscard]] int floored(std::size_t i) const { return floored_[i]; }
  // Whether entries i and j are in one group (they were seen applicable together, directly or
  // through others).
  [[nodiscard]] bool same_group(std::size_t i, std::size_t j) const { return root(i) == root(j); }

  bool operator==(const PlayWeights&) const = default;

 private:
  [[nodiscard]] std::size_t root(std::size_t i) const;
  // Joins two groups' roots, bringing them to one scale; returns the new root.
  std::size_t unite(std::size_t a, std::size_t b);
  // Rescales the group of `root` when its best weight is out of range.
  void keep_in_range(const AdaptationConfig& cfg, std::size_t root);

  std::vector<double> weights_;
  std::vector<std::size_t> parent_;  // union-find forest (no path compression: the tree is tiny)
  // Per root: the power of two the group's weights have been multiplied by since the start, so
  // that the rule's own weight is weights_[i] * 2^-scale_exp_[root(i)].
  std::vector<int> scale_exp_;
  std::vector<int> floored_;
};

[[nodiscard]] std::string_view to_string(AdaptationRule rule);

}  // namespace playmaker::play
