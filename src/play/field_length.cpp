#include "playmaker/play/field_length.h"

namespace playmaker::play {

double size_of(FieldSize size, const FieldGeometry& field) {
  switch (size) {
    case FieldSize::kHalfLength:
      return field.half_length_m();
    case FieldSize::kHalfWidth:
      return field.half_width_m();
    case FieldSize::kGoalHalfWidth:
      return 0.5 * field.goal_width_m;
    case FieldSize::kDefenseDepth:
      return field.defense_depth_m;
    case FieldSize::kDefenseHalfWidth:
      return 0.5 * field.defense_width_m;
    case FieldSize::kPenaltyMark:
      return field.penalty_mark_distance_m;
    case FieldSize::kCenterRadius:
      return field.center_circle_radius_m;
  }
  return 0.0;
}

std::optional<FieldCoefficients> find_field_term(std::string_view name) {
  for (const auto& s : kFieldSizeNames) {
    if (s.name == name) {
      FieldCoefficients c{};
      c[static_cast<std::size_t>(s.size)] = 1.0;
      return c;
    }
  }
  for (const auto& l : kFieldLandmarks)
    if (l.name == name) return l.per_size;
  return std::nullopt;
}

double on(const FieldCoefficients& per_size, const FieldGeometry& field) {
  double sum_m = 0.0;
  for (const auto& s : kFieldSizeNames) {
    const double k = per_size[static_cast<std::size_t>(s.size)];
    if (k != 0.0) sum_m += k * size_of(s.size, field);
  }
  return sum_m;
}

bool any(const FieldCoefficients& per_size) {
  for (const double k : per_size)
    if (k != 0.0) return true;
  return false;
}

}  // namespace playmaker::play
