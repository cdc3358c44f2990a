// libFuzzer target for the SSL-Vision packet decoder: any bytes from the network must give a
// value or nullopt, never a crash, a hang or undefined behaviour, and every packet is counted.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "playmaker/vision/ssl_vision_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static playmaker::vision::SslVisionDecoder decoder;
  const auto before = decoder.stats();
  const auto packet = decoder.decode(std::span<const std::uint8_t>(data, size));
  const auto& after = decoder.stats();
  if (after.packets != before.packets + 1) std::abort();
  if (packet.has_value() == (after.dropped() != before.dropped())) std::abort();
  if (packet && packet->detection) {
    for (const auto& r : packet->detection->robots_blue)
      if (r.id > 15 || !r.pos_m.allFinite()) std::abort();
    for (const auto& b : packet->detection->balls)
      if (!b.pos_m.allFinite()) std::abort();
  }
  return 0;
}
