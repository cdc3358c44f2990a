// libFuzzer target for the learned-weights file (play/weights.h), the .plb text that the strategy
// reads at start and writes on every stop:
//   - any text through parse_weights: every entry has a finite weight > 0 and a one-word name,
//     every error is "fuzz.plb:LINE:COL: error: ..." with LINE and COL inside the text;
//   - what was read, written back with format_weights under a header made of the input's first
//     bytes, reads again to the same entries bit for bit and without errors (a header never
//     injects or hides an entry).
// Seeds: tools/fuzz/seeds/weights/ (our playbooks). Run by `tools/test --fuzz`.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "playmaker/play/weights.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

// "fuzz.plb:LINE:COL: error: message" with 1 <= LINE <= lines and 1 <= COL <= length + 1.
void check_error(std::string_view e, std::string_view text) {
  constexpr std::string_view kFile = "fuzz.plb:";
  check(e.substr(0, kFile.size()) == kFile);
  e.remove_prefix(kFile.size());
  int line = 0, column = 0;
  auto r = std::from_chars(e.data(), e.data() + e.size(), line);
  check(r.ec == std::errc() && r.ptr < e.data() + e.size() && *r.ptr == ':');
  e.remove_prefix(static_cast<std::size_t>(r.ptr - e.data()) + 1);
  r = std::from_chars(e.data(), e.data() + e.size(), column);
  check(r.ec == std::errc());
  e.remove_prefix(static_cast<std::size_t>(r.ptr - e.data()));
  constexpr std::string_view kError = ": error: ";
  check(e.substr(0, kError.size()) == kError && e.size() > kError.size());

  std::size_t lines = 1;
  for (const char c : text) lines += c == '\n';
  check(line >= 1 && static_cast<std::size_t>(line) <= lines);
  check(column >= 1 && static_cast<std::size_t>(column) <= text.size() + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = playmaker::play::parse_weights(text, "fuzz.plb");
  for (const auto& e : parsed.errors) check_error(e, text);
  for (const auto& entry : parsed.entries) {
    check(std::isfinite(entry.weight) && entry.weight > 0.0);
    check(!entry.name.empty());
    for (const char c : entry.name) check(c != ' ' && c != '\t' && c != '\r' && c != '\n');
  }

  const std::string_view header = text.substr(0, std::min<std::size_t>(size, 64));
  const std::string written = playmaker::play::format_weights(parsed.entries, header);
  const auto again = playmaker::play::parse_weights(written, "fuzz.plb");
  check(again.errors.empty());
  check(again.entries == parsed.entries);
  return 0;
}
