#pragma once
// The standard 2010 robot pattern (ssl-protocols.md §4; ssl-rules robots.adoc): a team-colour
// centre dot of 50 mm and four 40 mm id dots, pink or green, at 65 mm from the centre.

#include <array>
#include <optional>

#include "playmaker/core/geometry.h"

namespace playmaker::vision {

// The four id-dot slots, in the robot frame (+x forward, +y left). The two dots of one side are
// 90° apart around the centre, as the other side's are: a robot seen with only those two has two
// orientations that fit (its position is right with either); any other two, three or four dots
// fix it.
enum PatternSlot { kFrontLeft = 0, kFrontRight = 1, kBackLeft = 2, kBackRight = 3 };

inline constexpr double kCenterDotDiameterM = 0.050;
inline constexpr double kIdDotDiameterM = 0.040;
[[nodiscard]] inline const std::array<Vec2, 4>& kIdDotOffsetsM() {
  static const std::array<Vec2, 4> offsets{Vec2{0.035, 0.054772}, Vec2{0.035, -0.054772},
                                           Vec2{-0.054772, 0.035}, Vec2{-0.054772, -0.035}};
  return offsets;
}

// true = pink, false = green, per slot (FL, FR, BL, BR), for pattern ids 0..15.
[[nodiscard]] std::array<bool, 4> pattern_pink(int id);
// The id whose pattern has these colours (always exists: the 16 ids use every combination).
[[nodiscard]] int pattern_id(const std::array<bool, 4>& pink);

}  // namespace playmaker::vision
