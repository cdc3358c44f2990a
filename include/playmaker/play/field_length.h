#pragma once
// Lengths that scale with the field (plays/README.md "Field lengths"): `(their_defense - 300)`,
// `(0.5 hl)`. A FieldLength is a constant in metres plus a multiple of each of the field's sizes;
// the landmarks (their_goal, our_defense, ...) fold into the sizes' coefficients when the text is
// read, so evaluating one on a FieldGeometry is a dot product.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "playmaker/core/field.h"

namespace playmaker::play {

// The sizes a field length may be a multiple of, in the order of FieldCoefficients.
enum class FieldSize {
  kHalfLength,        // hl: goal line to the centre line
  kHalfWidth,         // hw: touch line to the centre
  kGoalHalfWidth,     // gw: half the goal mouth
  kDefenseDepth,      // dd: the defense area's depth from the goal line
  kDefenseHalfWidth,  // dw: half the defense area's width
  kPenaltyMark,       // pm: the penalty mark's distance from the goal line (the goal centre)
  kCenterRadius,      // cr: the centre circle's radius
};
inline constexpr std::size_t kFieldSizes = 7;
// Coefficient of each FieldSize, dimensionless (a length is coefficient × size).
using FieldCoefficients = std::array<double, kFieldSizes>;

struct FieldSizeInfo {
  FieldSize size;
  std::string_view name;
};
inline constexpr std::array<FieldSizeInfo, kFieldSizes> kFieldSizeNames{{
    {FieldSize::kHalfLength, "hl"},
    {FieldSize::kHalfWidth, "hw"},
    {FieldSize::kGoalHalfWidth, "gw"},
    {FieldSize::kDefenseDepth, "dd"},
    {FieldSize::kDefenseHalfWidth, "dw"},
    {FieldSize::kPenaltyMark, "pm"},
    {FieldSize::kCenterRadius, "cr"},
}};

// A landmark on x in our attack frame (+x toward their goal) as coefficients of the sizes.
struct FieldLandmarkInfo {
  std::string_view name;
  FieldCoefficients per_size;
};
inline constexpr std::array<FieldLandmarkInfo, 6> kFieldLandmarks{{
    {"their_goal", {1, 0, 0, 0, 0, 0, 0}},      // hl
    {"our_goal", {-1, 0, 0, 0, 0, 0, 0}},       // -hl
    {"their_defense", {1, 0, 0, -1, 0, 0, 0}},  // hl - dd
    {"our_defense", {-1, 0, 0, 1, 0, 0, 0}},    // -hl + dd
    {"their_penalty", {1, 0, 0, 0, 0, -1, 0}},  // hl - pm
    {"our_penalty", {-1, 0, 0, 0, 0, 1, 0}},    // -hl + pm
}};

// The size's length on `field`, metres.
[[nodiscard]] double size_of(FieldSize size, const FieldGeometry& field);
// The coefficients of a size or landmark name ("hl", "their_defense"); nullopt when unknown.
[[nodiscard]] std::optional<FieldCoefficients> find_field_term(std::string_view name);
// sum of coefficient × size on `field`, metres.
[[nodiscard]] double on(const FieldCoefficients& per_size, const FieldGeometry& field);
[[nodiscard]] bool any(const FieldCoefficients& per_size);

struct FieldLength {
  double m = 0.0;                // the constant part, metres
  FieldCoefficients per_size{};  // multiples of the sizes; all zero for a plain length

  [[nodiscard]] double on(const FieldGeometry& field) const {
    return m + play::on(per_size, field);
  }
  [[nodiscard]] bool relative() const { return any(per_size); }
  bool operator==(const FieldLength&) const = default;
};

}  // namespace playmaker::play
