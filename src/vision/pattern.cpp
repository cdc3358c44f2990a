#include "playmaker/vision/pattern.h"

namespace playmaker::vision {

namespace {

// FL FR BL BR, 1 = pink; the ID table of ssl-protocols.md §4.
constexpr std::array<std::array<bool, 4>, 16> kTable{{
    {1, 1, 0, 1},
    {0, 1, 0, 1},
    {0, 0, 0, 1},
    {1, 0, 0, 1},  // 0..3
    {1, 1, 1, 0},
    {0, 1, 1, 0},
    {0, 0, 1, 0},
    {1, 0, 1, 0},  // 4..7
    {0, 0, 0, 0},
    {1, 1, 1, 1},
    {1, 1, 0, 0},
    {0, 0, 1, 1},  // 8..11
    {0, 1, 0, 0},
    {0, 1, 1, 1},
    {1, 0, 0, 0},
    {1, 0, 1, 1},  // 12..15
}};

}  // namespace

std::array<bool, 4> pattern_pink(int id) {
  if (id < 0 || id > 15) return {false, false, false, false};
  return kTable[static_cast<std::size_t>(id)];
}

int pattern_id(const std::array<bool, 4>& pink) {
  for (std::size_t id = 0; id < kTable.size(); ++id)
    if (kTable[id] == pink) return static_cast<int>(id);
  return -1;
}

}  // namespace playmaker::vision
