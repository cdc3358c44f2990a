// playmaker render FILE --png OUT.png | --svg OUT.svg [--at S]
// playmaker render FILE --video OUT.mp4 [--from S] [--to S] [--speed X] [--fps N]
//                  [--width W] [--height H] [--team blue|yellow|both|none]
//   pictures of a log (ours from `sim --log`, or any team's): the field, robots, ball and its
//   trail, referee state and score, and from our frame records each robot's path, target, role
//   and tactic and each team's play (render/scene.h). A still at log time --at; a video from
//   --from to --to (default: the whole log) at --speed log seconds per video second.

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <string>

#include "commands.h"
#include "experiment/progress.h"
#include "log_player.h"
#include "render/scene.h"
#include "render/video.h"

namespace playmaker::app {
namespace {

struct RenderCliOptions {
  std::string file;
  std::string png;
  std::string svg;
  std::string video;
  double at_s = 0.0;
  double from_s = 0.0;
  double to_s = -1.0;  // < 0: the log's end
  double speed = 1.0;
  double fps = 30.0;
  int width_px = 1280;
  int height_px = 720;
  std::string team = "both";
};

render::SceneOptions scene_options(const RenderCliOptions& o) {
  return {.width_px = o.width_px,
          .height_px = o.height_px,
          .blue_overlays = o.team == "both" || o.team == "blue",
          .yellow_overlays = o.team == "both" || o.team == "yellow"};
}

int render_still(const RenderCliOptions& o) {
  LogPlayer player(o.file);
  render::BallTrail trail;
  if (!render::advance_with_trail(player, o.at_s, trail) && player.moment().t_s < o.at_s) {
    fmt::print(stderr,
               "playmaker render: the log ends at {:.3f} s, before --at {:.3f} s: drawing its "
               "last moment\n",
               player.moment().t_s, o.at_s);
  }
  const render::SceneOptions scene = scene_options(o);
  if (!o.png.empty()) {
    render::write_png(o.png, player.moment(), trail, scene);
    fmt::print("Written: {} ({:.3f} s)\n", o.png, player.moment().t_s);
  }
  if (!o.svg.empty()) {
    render::write_svg(o.svg, player.moment(), trail, scene);
    fmt::print("Written: {} ({:.3f} s)\n", o.svg, player.moment().t_s);
  }
  return 0;
}

int render_video(const RenderCliOptions& o) {
  render::VideoSettings s{.log = o.file,
                          .out = o.video,
                          .from_s = o.from_s,
                          .to_s = {},
                          .speed = o.speed,
                          .fps = o.fps,
                          .scene = scene_options(o)};
  if (o.to_s >= 0.0) s.to_s = o.to_s;
  experiment::ProgressBar bar("frames");
  // Only for renders that take a while, redrawn at most ten times a second.
  const auto start = std::chrono::steady_clock::now();
  auto last_drawn = start;
  const auto progress = [&](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start < std::chrono::seconds(1)) return;
    if (done < total && now - last_drawn < std::chrono::milliseconds(100)) return;
    last_drawn = now;
    bar.update(done, total);
  };
  const auto wall_start = std::chrono::steady_clock::now();
  const render::VideoSummary v = render::render_video(s, progress);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (v.log_ended) {
    fmt::print(stderr,
               "playmaker render: the log ends at {:.3f} s, before --to: its last moment is held "
               "to the end\n",
               v.log_duration_s);
  }
  const double shown_s = v.to_s - v.from_s;
  fmt::print("Written: {} ({} frames, log {:.3f} to {:.3f} s, in {:.1f} s: {:.1f}x real time)\n",
             o.video, v.frames, v.from_s, v.to_s, wall_s, wall_s > 0.0 ? shown_s / wall_s : 0.0);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "render", "Draw a log (ours or any team's) as a picture (PNG, SVG) or a video (MP4)");
  auto o = std::make_shared<RenderCliOptions>();
  cmd->add_option("file", o->file, "the log (.log or .log.gz)")->required();
  cmd->add_option("--png", o->png, "write the moment --at as a PNG");
  cmd->add_option("--svg", o->svg, "write the moment --at as an SVG");
  cmd->add_option("--at", o->at_s, "log time of the picture, seconds from the first record")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--video", o->video, "write a video (MPEG-4, .mp4)");
  cmd->add_option("--from", o->from_s, "log time of the video's first frame (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--to", o->to_s, "log time of its last frame (default: the log's end)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--speed", o->speed, "log seconds a video second shows (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fps", o->fps, "video frames a second (default 30)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--width", o->width_px, "image width in pixels (default 1280)")
      ->check(CLI::Range(16, 16384));
  cmd->add_option("--height", o->height_px, "image height in pixels (default 720)")
      ->check(CLI::Range(16, 16384));
  cmd->add_option("--team", o->team,
                  "whose frame records to draw: paths, targets, roles, play (default both)")
      ->check(CLI::IsMember({"blue", "yellow", "both", "none"}));
  cmd->callback([o, exit_code] {
    if (o->png.empty() && o->svg.empty() && o->video.empty()) {
      fmt::print(stderr, "playmaker render: give --png, --svg or --video\n");
      *exit_code = 2;
      return;
    }
    *exit_code = guarded("render", [&] {
      if (!o->png.empty() || !o->svg.empty()) {
        if (const int rc = render_still(*o); rc != 0) return rc;
      }
      if (!o->video.empty()) return render_video(*o);
      return 0;
    });
  });
}

}  // namespace playmaker::app
