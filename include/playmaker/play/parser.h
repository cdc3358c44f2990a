#pragma once
// The play language's parser: .ply play files and .plb playbooks (play-language-facts.md
// §1.1–§1.7, plays/README.md). Play files are untrusted input typed at a competition table:
// every error is a Diagnostic that points at the text (`file:line:col: error: message`), several
// per file up to a cap, with recovery at the next line. Nothing unknown is dropped silently.
// Pure functions of the text, apart from load_* which read files.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "playmaker/play/ast.h"

namespace playmaker::play {

struct Diagnostic {
  std::string file;
  int line = 0;    // 1-based; 0 when the error is about the whole file (it cannot be read)
  int column = 0;  // 1-based; 0 with line 0
  std::string message;

  // GNU style: "file:line:col: error: message" ("file: error: message" without a line).
  [[nodiscard]] std::string to_string() const;
  bool operator==(const Diagnostic&) const = default;
};

// `value` is set when the input could be used: a play only when it has no error; a playbook
// whenever the file could be read, holding the entries that loaded (see load_playbook).
template <typename T>
struct ParseResult {
  std::optional<T> value;
  std::vector<Diagnostic> diagnostics;

  [[nodiscard]] bool ok() const { return value.has_value() && diagnostics.empty(); }
};

// A play file stops being parsed after this many errors (one more diagnostic says so).
inline constexpr int kMaxErrorsPerFile = 20;
// Plays have 1 to kMaxRoles roles (CMDragons: exactly 4; our extension, plays/README.md): enough
// for Division A's 11 robots, one of them the goalie.
inline constexpr int kMaxRoles = 10;

[[nodiscard]] ParseResult<Play> parse_play(std::string_view text, std::string file);
// Reads and parses a .ply file; an unreadable file is one diagnostic without a line.
[[nodiscard]] ParseResult<Play> load_play(const std::filesystem::path& path);

// Resolves a playbook entry's name to its parsed play; nullopt when there is no such play.
using PlayLoader = std::function<std::optional<ParseResult<Play>>(const std::string& name)>;

// `weight name` lines (`#` comments, blank lines). Each name is loaded with `load`; an entry whose
// play is missing or has errors, or whose weight is not > 0, is reported at its line and left out,
// and the rest still loads. The play's own diagnostics are passed on as they are.
[[nodiscard]] ParseResult<Playbook> parse_playbook(std::string_view text, std::string file,
                                                   const PlayLoader& load);
// Reads a .plb file; a name resolves to `<name>.ply` in the playbook's folder (as in CMDragons).
[[nodiscard]] ParseResult<Playbook> load_playbook(const std::filesystem::path& path);

}  // namespace playmaker::play
