// libFuzzer target for the play language: any bytes as a .ply play and as a .plb playbook (whose
// entries resolve to a fixed small play or to nothing). The parser must never crash, hang or
// read out of bounds, and every diagnostic must point inside the text. Seeds:
// tools/fuzz/seeds/play_parser/ (our own plays). Run by `tools/test --fuzz`.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "playmaker/play/parser.h"

namespace {

void check_located(const std::vector<playmaker::play::Diagnostic>& diags, std::string_view text) {
  // Lines are 1-based and at most one past the last newline; columns are 1-based.
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  for (const auto& d : diags) {
    if (d.line < 1 || static_cast<std::size_t>(d.line) > lines + 1 || d.column < 1) std::abort();
    if (d.message.empty()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto play = playmaker::play::parse_play(text, "fuzz.ply");
  check_located(play.diagnostics, text);
  // A play is produced exactly when there is no error.
  if (play.value.has_value() != play.diagnostics.empty()) std::abort();
  if (play.value &&
      (play.value->roles.empty() ||
       play.value->roles.size() > static_cast<std::size_t>(playmaker::play::kMaxRoles)))
    std::abort();

  const playmaker::play::PlayLoader loader = [](const std::string& name)
      -> std::optional<playmaker::play::ParseResult<playmaker::play::Play>> {
    if (name.size() % 2 == 0) return std::nullopt;
    return playmaker::play::parse_play("PLAY F\nROLE 1\n\tshoot A\n", name + ".ply");
  };
  const auto book = playmaker::play::parse_playbook(text, "fuzz.plb", loader);
  if (!book.value) std::abort();
  for (const auto& d : book.diagnostics)
    if (d.file == "fuzz.plb" && (d.line < 1 || d.column < 1)) std::abort();
  return 0;
}
