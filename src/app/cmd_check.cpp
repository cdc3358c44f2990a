// playmaker check PATH...: the play linter. Checks play files (.ply), playbooks (.plb, with every
// play they name) and folders of them (recursively); prints every diagnostic, GNU style, or a
// one-line summary when all is clean.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "commands.h"
#include "playmaker/play/parser.h"

namespace playmaker::app {
namespace {

namespace fs = std::filesystem;

struct CheckTally {
  int plays = 0;
  int playbooks = 0;
  std::vector<play::Diagnostic> diagnostics;
};

void check_file(const fs::path& path, CheckTally* tally) {
  const auto append = [&](const std::vector<play::Diagnostic>& diags) {
    tally->diagnostics.insert(tally->diagnostics.end(), diags.begin(), diags.end());
  };
  if (path.extension() == ".plb") {
    ++tally->playbooks;
    append(play::load_playbook(path).diagnostics);
  } else if (path.extension() == ".ply") {
    ++tally->plays;
    append(play::load_play(path).diagnostics);
  } else {
    tally->diagnostics.push_back({path.string(), 0, 0, "not a play (.ply) or a playbook (.plb)"});
  }
}

void check_path(const fs::path& path, CheckTally* tally) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(path, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const auto ext = it->path().extension();
      if ((ext == ".ply" || ext == ".plb") && it->is_regular_file(ec)) files.push_back(it->path());
    }
    if (ec) tally->diagnostics.push_back({path.string(), 0, 0, "cannot list: " + ec.message()});
    std::sort(files.begin(), files.end());
    for (const auto& f : files) check_file(f, tally);
    return;
  }
  if (!fs::exists(path, ec)) {
    tally->diagnostics.push_back({path.string(), 0, 0, "no such file or folder"});
    return;
  }
  check_file(path, tally);
}

}  // namespace

void add_check_command(CLI::App& app, int* exit_code) {
  auto* cmd =
      app.add_subcommand("check", "Lint play files (.ply), playbooks (.plb) and folders of them");
  auto paths = std::make_shared<std::vector<std::string>>();
  cmd->add_option("paths", *paths, "play files, playbooks or folders")->required();
  cmd->callback([paths, exit_code] {
    CheckTally tally;
    for (const auto& p : *paths) check_path(p, &tally);
    // A play is reported once even when a playbook and the folder both name it.
    std::set<std::tuple<std::string, int, int, std::string>> seen;
    std::set<std::string> files_with_errors;
    int errors = 0;
    for (const auto& d : tally.diagnostics) {
      if (!seen.emplace(d.file, d.line, d.column, d.message).second) continue;
      fmt::print(stderr, "{}\n", d.to_string());
      files_with_errors.insert(d.file);
      ++errors;
    }
    const std::string what =
        fmt::format("{} play{} and {} playbook{}", tally.plays, tally.plays == 1 ? "" : "s",
                    tally.playbooks, tally.playbooks == 1 ? "" : "s");
    if (errors == 0) {
      fmt::print("checked {}: no errors\n", what);
      *exit_code = 0;
    } else {
      fmt::print(stderr, "checked {}: {} error{} in {} file{}\n", what, errors,
                 errors == 1 ? "" : "s", files_with_errors.size(),
                 files_with_errors.size() == 1 ? "" : "s");
      *exit_code = 1;
    }
  });
}

}  // namespace playmaker::app
