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
  return kTable[id];
}

int pattern_id(const std::array<bool, 4>& pink) {
  for (int id = 0; id < 16; ++id)
    if (kTable[id] == pink) return id;
  return -1;
}

}  // namespace playmaker::vision
