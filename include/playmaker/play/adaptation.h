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
// Safe range (our addition; the 2002 code had neither floor nor ceiling): after every update the
// whole weight vector is kept within [min_weight, max_weight]. When the largest weight exceeds
// max_weight every weight is divided by the same factor (ratios, and so selection probabilities
// among plays above the floor, are unchanged); then any weight below min_weight is raised to it,
// so that a play that failed often keeps a small chance and can recover. A non-finite result
// (which finite inputs cannot give, but a hand-edited file might) is replaced by the bound it is
// nearest. With the defaults (1e-4, 1e4) a play reaches the floor after ~7 straight failures.

#include <span>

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
  // The safe range of every weight (see the header comment).
  double min_weight = 1e-4;
  double max_weight = 1e4;

  bool operator==(const AdaptationConfig&) const = default;
};

// Keys: enabled, rule (competition | normalized), c_succeeded, c_completed, c_aborted, c_failed,
// normalized_factor, min_probability, min_weight, max_weight.
void read(config::Node& node, AdaptationConfig& cfg);

// The new weight of a play that had `weight`, was selected with probability
// `selected_probability`, and ended with `outcome` (before the range is applied). Unchanged when
// adaptation is disabled.
[[nodiscard]] double adapted_weight(const AdaptationConfig& cfg, double weight,
                                    double selected_probability, Outcome outcome);

// Brings every weight into [min_weight, max_weight] as the header describes.
void keep_in_range(const AdaptationConfig& cfg, std::span<double> weights);

// adapted_weight on weights[index], then keep_in_range on all of them.
void adapt(const AdaptationConfig& cfg, std::span<double> weights, std::size_t index,
           double selected_probability, Outcome outcome);

[[nodiscard]] std::string_view to_string(AdaptationRule rule);

}  // namespace playmaker::play
