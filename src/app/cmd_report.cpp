// playmaker report FILE [--out DIR]
//   a recorded match's report (log_report.h): prints the summary `playmaker sim` prints (score,
//   goals, each team's plays with selections, outcomes and weights, and here also the time each
//   ran and the goals during it) and writes DIR/report.md with the plots DIR/<colour>-weights.png
//   and DIR/<colour>-outcomes.png. DIR defaults to the log's name without its extension and
//   "-report" (match.log.gz -> match-report/).

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "commands.h"
#include "log_report.h"

namespace playmaker::app {
namespace {

std::string summary_text(const LogReport& r) {
  std::string out = fmt::format("Score: {} {} - {} {}   ({:.0f} s of log)\n", r.blue.name,
                                r.score_blue, r.score_yellow, r.yellow.name, r.duration_s);
  for (const GoalReport& g : r.goals)
    out += fmt::format("  goal {} at {:.1f} s\n", to_string(g.scored_by), g.t_s);
  for (const TeamLogReport* t : {&r.blue, &r.yellow}) {
    out += fmt::format("\n{} ({}): {} goals\n", to_string(t->color), t->name, t->goals);
    if (!t->ours) {
      out += "  no Playmaker frame records\n";
      continue;
    }
    out += fmt::format("  {:<34} {:>5} {:>5} {:>5} {:>5} {:>5} {:>8} {:>4} {:>4} {:>9}\n", "play",
                       "sel", "succ", "comp", "abrt", "fail", "run s", "for", "agst", "weight");
    for (const PlayReport& p : t->plays) {
      out += fmt::format("  {:<34} {:>5} {:>5} {:>5} {:>5} {:>5} {:>8.1f} {:>4} {:>4} {:>9.3f}\n",
                         p.name, p.selections, p.succeeded, p.completed, p.aborted, p.failed,
                         p.time_run_s, p.goals_for, p.goals_against, p.weight);
    }
  }
  return out;
}

std::filesystem::path default_out(const std::filesystem::path& log) {
  std::string stem = log.filename().string();
  for (const std::string ext : {".gz", ".log"})
    if (stem.size() > ext.size() && stem.ends_with(ext)) stem.resize(stem.size() - ext.size());
  return log.parent_path() / (stem + "-report");
}

}  // namespace

void add_report_command(CLI::App& app, int* exit_code) {
  struct Options {
    std::string file;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "report",
      "A recorded match's report: plays, outcomes, time run, goals, weights (Markdown, "
      "PNG plots)");
  cmd->add_option("file", o->file, "the log (.log or .log.gz)")->required();
  cmd->add_option("--out", o->out, "the directory to write into (default: LOG-report/)");
  cmd->callback([o, exit_code] {
    *exit_code = guarded("report", [&] {
      const LogReport r = make_log_report(o->file);
      const std::filesystem::path dir =
          o->out.empty() ? default_out(o->file) : std::filesystem::path(o->out);
      std::filesystem::create_directories(dir);
      const std::vector<std::string> plots = write_report_plots(r, dir);
      const auto md = dir / "report.md";
      std::ofstream f(md);
      f << to_markdown(r, plots);
      f.close();
      if (!f) throw std::runtime_error(md.string() + ": cannot be written");
      fmt::print("{}\nWritten: {}", summary_text(r), md.string());
      for (const std::string& p : plots) fmt::print(", {}", (dir / p).string());
      fmt::print("\n");
      return 0;
    });
  });
}

}  // namespace playmaker::app
