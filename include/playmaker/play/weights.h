#pragma once
// Learned play weights on disk, in the playbook (.plb) format (play-language-facts.md §1.1): one
// `weight name` pair per line, `#` comment lines. CMDragons wrote `running.plb` on every Stop; we
// write the same kind of file, but atomically (a temporary file beside it, fsync, rename, fsync of
// the folder), so that a crash or power loss mid-write leaves either the old file or the new one,
// never a torn one. Weights are written with 17 significant digits: a reload gives the same
// doubles bit for bit.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace playmaker::play {

struct WeightEntry {
  std::string name;  // the play's playbook name (PlaybookEntry::name)
  double weight = 1.0;
  bool operator==(const WeightEntry&) const = default;
};

// The .plb text: `header` as `#` comment lines (may be empty), then one "weight<TAB>name" line
// per entry, in order.
[[nodiscard]] std::string format_weights(std::span<const WeightEntry> entries,
                                         std::string_view header = {});

struct WeightsParse {
  std::vector<WeightEntry> entries;
  // GNU-style diagnostics, "file:line:col: error: ...". A bad line is skipped; the others load.
  std::vector<std::string> errors;
};

// Reads .plb text. Weights must be finite and > 0 (as CMDragons' loader demands); a name is one
// word. `file_name` is used in the diagnostics only.
[[nodiscard]] WeightsParse parse_weights(std::string_view text, std::string_view file_name);

struct WriteResult {
  bool ok = false;
  std::string error;  // why not, with the path and errno text
};

// Replaces `path` with `contents` atomically (temp + fsync + rename + fsync of the folder). On
// failure the old file, if any, is untouched and the temporary file is removed.
[[nodiscard]] WriteResult write_file_atomically(const std::filesystem::path& path,
                                                std::string_view contents);

// format_weights + write_file_atomically.
[[nodiscard]] WriteResult save_weights(const std::filesystem::path& path,
                                       std::span<const WeightEntry> entries,
                                       std::string_view header = {});

// parse_weights of the file; nullopt when it cannot be read (e.g. it does not exist yet).
[[nodiscard]] std::optional<WeightsParse> load_weights(const std::filesystem::path& path);

}  // namespace playmaker::play
