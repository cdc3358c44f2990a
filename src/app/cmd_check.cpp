// playmaker check PATH...: the play linter. Checks play files (.ply), playbooks (.plb, with every
// play they name) and folders of them (recursively); prints every diagnostic, GNU style, or a
// one-line summary when all is clean.
//
// With --field FILE (config/fields/*.yaml) it also evaluates every absolute-origin coordinate on
// that field, both ways for the side letters that reflect (B, S, O), and warns where one is off
// the field (beyond the boundary) or where a robot is sent inside a defense area it may not enter:
// their defense area for everyone, ours for all but the goalie. Warnings print as
// "file:line:col: warning: ..." and do not change the exit code.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "commands.h"
#include "playmaker/core/config.h"
#include "playmaker/core/field.h"
#include "playmaker/play/coordinates.h"
#include "playmaker/play/parser.h"

namespace playmaker::app {
namespace {

namespace fs = std::filesystem;

struct CheckTally {
  int plays = 0;
  int playbooks = 0;
  std::vector<play::Diagnostic> diagnostics;
  std::vector<play::Diagnostic> warnings;
  std::optional<FieldGeometry> field;  // --field: the plays' coordinates are judged on it
};

// Whether a tactic's coordinate parameter is where the robot goes (a destination), rather than a
// point it aims at (shoot's, steal's target) or stands off (defend_point's point, a defended
// segment's ends): only destinations may not lie in a defense area. Every region is one.
bool goes_to(const play::TacticCall& call, const play::Param& p) {
  if (p.kind == play::Param::Kind::kRegion) return true;
  return call.name == "position" || call.name == "position_for_start" ||
         call.name == "dribble_to_position";
}

bool strictly_inside(const Rect& r, const Vec2& p) {
  constexpr double kEdgeM = 1e-9;  // a point on the area's line (`their_defense`) is not in it
  return p.x() > r.min.x() + kEdgeM && p.x() < r.max.x() - kEdgeM && p.y() > r.min.y() + kEdgeM &&
         p.y() < r.max.y() - kEdgeM;
}

// One point of a coordinate or a region on the field: the warnings it earns (at most one).
std::optional<std::string> judge(const FieldGeometry& f, const Vec2& p_m, bool destination,
                                 bool goalie) {
  const Rect walls = f.walled_area();
  constexpr double kEdgeM = 1e-9;
  if (p_m.x() < walls.min.x() - kEdgeM || p_m.x() > walls.max.x() + kEdgeM ||
      p_m.y() < walls.min.y() - kEdgeM || p_m.y() > walls.max.y() + kEdgeM)
    return fmt::format(
        "({:.3f}, {:.3f}) m is outside the field: {} is {} x {} m with {} m "
        "beyond the lines",
        p_m.x(), p_m.y(), f.name, f.length_m, f.width_m, f.boundary_width_m);
  if (!destination) return std::nullopt;
  if (strictly_inside(f.their_defense_area(), p_m))
    return fmt::format(
        "({:.3f}, {:.3f}) m is inside their defense area on {}: no robot of ours "
        "may go there",
        p_m.x(), p_m.y(), f.name);
  if (!goalie && strictly_inside(f.our_defense_area(), p_m))
    return fmt::format(
        "({:.3f}, {:.3f}) m is inside our defense area on {}: only the goalie may "
        "go there",
        p_m.x(), p_m.y(), f.name);
  return std::nullopt;
}

// The coordinate's position on `f` before any reflection, and whether its side letter reflects.
Vec2 on_field(const play::Coordinate& c, const FieldGeometry& f) {
  world::World w;
  w.field = f;
  play::Coordinate absolute = c;
  absolute.side = play::SideRef::kAbsolute;
  return play::evaluate(absolute, w);
}
bool reflects(const play::Coordinate& c) {
  return c.side == play::SideRef::kBall || c.side == play::SideRef::kStrong ||
         c.side == play::SideRef::kBallOrStrong;
}

// Absolute-origin coordinates and regions of a play on the field (ball-relative ones depend on
// where the ball will be: nothing to judge before the game).
void lint_on_field(const play::Play& play, const FieldGeometry& f,
                   std::vector<play::Diagnostic>* out) {
  const auto warn = [&](const play::SourceSpan& at, std::string message) {
    out->push_back({play.file, at.line, at.column, std::move(message)});
  };
  for (const play::Role& role : play.roles) {
    for (const play::TacticCall& call : role.tactics) {
      const bool goalie = call.name == "goalie";
      for (const play::Param& p : call.params) {
        const bool dest = goes_to(call, p);
        // The points to judge, each with whether its side letter reflects it.
        std::vector<std::pair<Vec2, bool>> points;
        const play::Coordinate* where = nullptr;
        std::string what;
        if (p.kind == play::Param::Kind::kCoordinate) {
          if (p.coordinate.origin != play::OriginRef::kAbsolute) continue;
          points.emplace_back(on_field(p.coordinate, f), reflects(p.coordinate));
          where = &p.coordinate;
          what = fmt::format("'{}' coordinate", call.name);
        } else if (p.kind == play::Param::Kind::kRegion) {
          const play::Region& r = p.region;
          if (r.p1.origin != play::OriginRef::kAbsolute ||
              (r.kind == play::Region::Kind::kRectangle &&
               r.p2.origin != play::OriginRef::kAbsolute))
            continue;
          what = fmt::format("'{}' region", call.name);
          world::World w;
          w.field = f;
          const Vec2 a = on_field(r.p1, f);
          if (r.kind == play::Region::Kind::kCircle) {
            const double rad = play::region_length_m(r.radius(), w);
            points.emplace_back(a, reflects(r.p1));
            for (const Vec2& d : {Vec2(rad, 0.0), Vec2(-rad, 0.0), Vec2(0.0, rad), Vec2(0.0, -rad)})
              points.emplace_back(Vec2(a + d), reflects(r.p1));
          } else {
            const Vec2 b = on_field(r.p2, f);
            const double hw = play::region_length_m(r.half_width(), w);
            const Vec2 axis = b - a;
            const Vec2 n = axis.norm() < 1e-9 ? Vec2(0.0, 1.0) : Vec2(perp(axis).normalized());
            const bool refl = reflects(r.p1) || reflects(r.p2);
            for (const Vec2& k : {Vec2(a + hw * n), Vec2(a - hw * n), Vec2(b + hw * n),
                                  Vec2(b - hw * n), Vec2(0.5 * (a + b))})
              points.emplace_back(k, refl);
          }
          where = &r.p1;
        } else {
          continue;
        }
        for (const auto& [v, refl] : points) {
          std::optional<std::string> problem = judge(f, v, dest, goalie);
          if (!problem && refl) problem = judge(f, Vec2(v.x(), -v.y()), dest, goalie);
          if (problem) {
            warn(p.kind == play::Param::Kind::kRegion ? p.region.span : where->span,
                 what + (refl ? " (reflected by its side letter) " : " ") + *problem);
            break;  // one warning per coordinate or region
          }
        }
      }
    }
  }
}

void check_file(const fs::path& path, CheckTally* tally) {
  const auto append = [&](const std::vector<play::Diagnostic>& diags) {
    tally->diagnostics.insert(tally->diagnostics.end(), diags.begin(), diags.end());
  };
  if (path.extension() == ".plb") {
    ++tally->playbooks;
    const auto book = play::load_playbook(path);
    append(book.diagnostics);
    if (tally->field && book.value)
      for (const auto& e : book.value->entries)
        lint_on_field(e.play, *tally->field, &tally->warnings);
  } else if (path.extension() == ".ply") {
    ++tally->plays;
    const auto loaded = play::load_play(path);
    append(loaded.diagnostics);
    if (tally->field && loaded.value) lint_on_field(*loaded.value, *tally->field, &tally->warnings);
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
  auto field_file = std::make_shared<std::string>();
  cmd->add_option("paths", *paths, "play files, playbooks or folders")->required();
  cmd->add_option("--field", *field_file,
                  "a field geometry (config/fields/*.yaml): also warn where a play's absolute "
                  "coordinate or region is off that field, or sends a robot into their defense "
                  "area (or ours, but for the goalie). Warnings print as 'warning:' and do not "
                  "change the exit code");
  cmd->callback([paths, field_file, exit_code] {
    CheckTally tally;
    if (!field_file->empty()) {
      try {
        config::Node node = config::Node::load_file(*field_file);
        FieldGeometry f;
        read(node, f);
        tally.field = f;
      } catch (const config::ConfigError& e) {
        fmt::print(stderr, "{}\n", e.what());
        fmt::print(stderr, "check: cannot read the field geometry {}\n", *field_file);
        *exit_code = 1;
        return;
      }
    }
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
    int warnings = 0;
    for (const auto& d : tally.warnings) {
      if (!seen.emplace(d.file, d.line, d.column, d.message).second) continue;
      fmt::print(stderr, "{}:{}:{}: warning: {}\n", d.file, d.line, d.column, d.message);
      ++warnings;
    }
    const std::string what =
        fmt::format("{} play{} and {} playbook{}", tally.plays, tally.plays == 1 ? "" : "s",
                    tally.playbooks, tally.playbooks == 1 ? "" : "s");
    const std::string on_field = tally.field
                                     ? fmt::format(" on {}: {} warning{}", tally.field->name,
                                                   warnings, warnings == 1 ? "" : "s")
                                     : std::string();
    if (errors == 0) {
      fmt::print("checked {}: no errors{}\n", what, on_field);
      *exit_code = 0;
    } else {
      fmt::print(stderr, "checked {}: {} error{} in {} file{}{}\n", what, errors,
                 errors == 1 ? "" : "s", files_with_errors.size(),
                 files_with_errors.size() == 1 ? "" : "s", on_field);
      *exit_code = 1;
    }
  });
}

}  // namespace playmaker::app
