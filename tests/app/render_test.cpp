// `playmaker render` (issue 15): a picture of a recorded simulated match shows the ball's orange
// where the simulator had the ball and a team's colour where it had that team's robot, and the
// carpet's green on empty field; the SVG and the video are written; the trail and the mapping.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app_config.h"
#include "harness.h"
#include "log_player.h"
#include "match.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/io/ssl_log.h"
#include "render/scene.h"
#include "render/video.h"

namespace playmaker::app::render {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() /
         ("playmaker-render-" + std::to_string(::getpid()) + "-" + name);
}

// The simulator's truth before a step, with the log time the step's records were stamped with.
struct Truth {
  double log_t_s = 0.0;
  sim::TruthState state;
};

// Four seconds of a match (the kickoff: the ball still on the centre spot, robots walking to
// their places and stopping), recorded once for the suite.
class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_path_ = new fs::path(temp_path("match.log.gz"));
    truths_ = new std::vector<Truth>();
    const AppConfig config = load_app_config(default_config_path());
    const play::Playbook book = load_playbook_or_throw(config.playbook, Logger::null());
    Harness h(config, {.seed = 5});
    place_match_formation(h, 5);
    h.add_team(match_team(h, TeamColor::kBlue, 5), book);
    h.add_team(match_team(h, TeamColor::kYellow, 5), book);
    io::LogRecorder recorder(*log_path_);
    h.record_to(&recorder);
    const double t0_s = h.sim().time_s();  // the first record's stamp
    for (int step = 0; step < 240; ++step) {
      truths_->push_back({h.sim().time_s() - t0_s, h.sim().truth()});
      h.step();
    }
    recorder.sync();
  }
  static void TearDownTestSuite() {
    fs::remove(*log_path_);
    delete log_path_;
    delete truths_;
  }

  static fs::path* log_path_;
  static std::vector<Truth>* truths_;
};
fs::path* Render::log_path_ = nullptr;
std::vector<Truth>* Render::truths_ = nullptr;

// The viewer's colours as 8-bit BGR (scene.cpp: ball 1.0/0.45/0.0, blue 0.16/0.40/1.0, yellow
// 1.0/0.86/0.0, carpet 0.05/0.42/0.14 as RGB).
const cv::Vec3b kOrange{0, 115, 255};
const cv::Vec3b kBlue{255, 102, 41};
const cv::Vec3b kYellow{0, 219, 255};
const cv::Vec3b kCarpet{36, 107, 13};

bool near(const cv::Vec3b& got, const cv::Vec3b& want, int tolerance = 12) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int{got[c]} - int{want[c]}) > tolerance) return false;
  return true;
}

std::string bgr(const cv::Vec3b& p) {
  std::ostringstream s;
  s << "BGR(" << int{p[0]} << ", " << int{p[1]} << ", " << int{p[2]} << ")";
  return s.str();
}

cv::Vec3b pixel_at(const cv::Mat& image, const ImageMapping& map, const Vec2& pos_vision_m) {
  const Vec2 px = map.to_image(pos_vision_m);
  return image.at<cv::Vec3b>(static_cast<int>(std::floor(px.y())),
                             static_cast<int>(std::floor(px.x())));
}

// The latest step at which the ball lay still (its trail then is a dot under it), at least a
// second in, when every camera frame of the kickoff formation has come through.
const Truth& still_moment(const std::vector<Truth>& truths) {
  for (auto it = truths.rbegin(); it != truths.rend(); ++it)
    if (it->log_t_s >= 1.0 && it->state.ball.vel_mps.norm() < 0.01) return *it;
  ADD_FAILURE() << "the ball never lay still";
  return truths.back();
}

// Robots that stood still (the camera's latency then does not move them off their pixels).
std::vector<sim::RobotTruth> still_robots(const Truth& t) {
  std::vector<sim::RobotTruth> out;
  for (const sim::RobotTruth& r : t.state.robots)
    if (r.vel_mps.norm() < 0.02 && std::abs(r.angular_radps) < 0.05) out.push_back(r);
  return out;
}

struct Still {
  LogMoment moment;
  cv::Mat image;
  ImageMapping map;
};

Still render_still(const fs::path& log, double t_s, const SceneOptions& options,
                   const std::string& name) {
  LogPlayer player(log);
  BallTrail trail;
  (void)advance_with_trail(player, t_s, trail);
  const fs::path png = temp_path(name);
  write_png(png, player.moment(), trail, options);
  Still s{player.moment(), cv::imread(png.string(), cv::IMREAD_COLOR),
          image_mapping(player.moment().field, options.width_px, options.height_px)};
  fs::remove(png);
  return s;
}

TEST_F(Render, AFrameShowsTheBallAndTheRobotsWhereTheSimulatorHadThem) {
  const Truth& t = still_moment(*truths_);
  const std::vector<sim::RobotTruth> robots = still_robots(t);
  const SceneOptions options{.width_px = 1280, .height_px = 720};
  const Still s = render_still(*log_path_, t.log_t_s, options, "frame.png");
  ASSERT_FALSE(s.image.empty());
  ASSERT_EQ(s.image.cols, 1280);
  ASSERT_EQ(s.image.rows, 720);
  ASSERT_TRUE(s.moment.ball_m.has_value());
  EXPECT_LT((*s.moment.ball_m - t.state.ball.pos_m).norm(), 0.02);  // vision saw it there

  // The ball is drawn over everything but the header.
  EXPECT_TRUE(near(pixel_at(s.image, s.map, t.state.ball.pos_m), kOrange))
      << "at the ball " << bgr(pixel_at(s.image, s.map, t.state.ball.pos_m));

  // The robots, on a picture without the overlays (a label under one robot may cover the next).
  // Each robot's id is written on its centre, so the colour is read half-way to its back.
  const Still plain = render_still(
      *log_path_, t.log_t_s,
      {.width_px = 1280, .height_px = 720, .blue_overlays = false, .yellow_overlays = false},
      "plain.png");
  int blue_checked = 0, yellow_checked = 0;
  for (const sim::RobotTruth& r : robots) {
    const Vec2 back_m =
        r.pose.pos_m - 0.05 * Vec2(std::cos(r.pose.theta_rad), std::sin(r.pose.theta_rad));
    const cv::Vec3b got = pixel_at(plain.image, plain.map, back_m);
    const bool blue = r.team == TeamColor::kBlue;
    EXPECT_TRUE(near(got, blue ? kBlue : kYellow))
        << to_string(r.team) << " robot " << r.id << ": " << bgr(got);
    // The other team's colour is not there.
    EXPECT_FALSE(near(got, blue ? kYellow : kBlue, 40));
    ++(blue ? blue_checked : yellow_checked);
  }
  EXPECT_GT(blue_checked, 0);
  EXPECT_GT(yellow_checked, 0);

  // Empty field: a point on the carpet half a metre from every robot and the ball and off the
  // lines shows the carpet's green (so that the checks above can fail).
  const FieldGeometry& f = plain.moment.field;
  int empty_checked = 0;
  for (double x = -f.half_length_m() + 0.1; x < f.half_length_m(); x += 0.1) {
    for (double y = -f.half_width_m() + 0.1; y < f.half_width_m(); y += 0.1) {
      const Vec2 p(x, y);
      bool clear = (p - t.state.ball.pos_m).norm() > 0.5;
      for (const sim::RobotTruth& r : t.state.robots)
        clear = clear && (p - r.pose.pos_m).norm() > 0.5;
      // Off the halfway and centre lines, the centre circle and the defense areas.
      clear = clear && std::abs(x) > 0.05 && std::abs(y) > 0.05 &&
              std::abs(p.norm() - f.center_circle_radius_m) > 0.05 &&
              !f.our_defense_area().contains(p, 0.05) && !f.their_defense_area().contains(p, 0.05);
      if (!clear) continue;
      const cv::Vec3b got = pixel_at(plain.image, plain.map, p);
      EXPECT_TRUE(near(got, kCarpet, 4)) << "empty field at " << x << ", " << y << ": " << bgr(got);
      EXPECT_FALSE(near(got, kOrange, 40));
      ++empty_checked;
    }
  }
  EXPECT_GT(empty_checked, 0);

  // The overlays (paths, targets, labels, the plays in the header) are drawn: the pictures with
  // and without them differ.
  cv::Mat diff;
  cv::absdiff(s.image, plain.image, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 100);
}

TEST_F(Render, AnSvgIsWritten) {
  LogPlayer player(*log_path_);
  BallTrail trail;
  (void)advance_with_trail(player, 2.0, trail);
  const fs::path svg = temp_path("frame.svg");
  write_svg(svg, player.moment(), trail, {});
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(svg);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("width=\"1280"), std::string::npos);
}

TEST_F(Render, AVideoHasAFrameForEveryStepOfLogTime) {
  const fs::path mp4 = temp_path("match.mp4");
  std::size_t last_done = 0, last_total = 0;
  const VideoSummary v = render_video({.log = *log_path_,
                                       .out = mp4,
                                       .from_s = 1.0,
                                       .to_s = 2.0,
                                       .speed = 2.0,
                                       .fps = 10.0,
                                       .scene = {.width_px = 320, .height_px = 180}},
                                      [&](std::size_t done, std::size_t total) {
                                        last_done = done;
                                        last_total = total;
                                      });
  // 1 s of log at 2x is 0.5 s of video: frames at 1.0, 1.2, ..., 2.0.
  EXPECT_EQ(v.frames, 6u);
  EXPECT_EQ(last_done, 6u);
  EXPECT_EQ(last_total, 6u);
  EXPECT_NEAR(v.to_s, 2.0, 1e-9);
  EXPECT_FALSE(v.log_ended);
  cv::VideoCapture in(mp4.string());
  ASSERT_TRUE(in.isOpened());
  int frames = 0;
  cv::Mat frame;
  while (in.read(frame)) {
    EXPECT_EQ(frame.cols, 320);
    EXPECT_EQ(frame.rows, 180);
    ++frames;
  }
  EXPECT_EQ(frames, 6);
  fs::remove(mp4);
}

TEST_F(Render, AVideoThatCannotBeWrittenNamesTheFile) {
  const fs::path out = "/nonexistent-folder/match.mp4";
  try {
    (void)render_video({.log = *log_path_, .out = out, .to_s = 0.5});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
}

TEST_F(Render, APictureThatCannotBeWrittenNamesTheFile) {
  LogPlayer player(*log_path_);
  BallTrail trail;
  const fs::path out = "/nonexistent-folder/frame.png";
  try {
    write_png(out, player.moment(), trail, {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
}

TEST_F(Render, PastTheLogsEndItsLastMomentIsDrawn) {
  LogPlayer player(*log_path_);
  BallTrail trail;
  EXPECT_FALSE(advance_with_trail(player, 1e4, trail));
  EXPECT_NEAR(player.moment().t_s, truths_->back().log_t_s, 1e-6);
  EXPECT_FALSE(trail.points().empty());
}

TEST(RenderInput, AFileThatIsNotALogIsNamed) {
  const fs::path bad = temp_path("not-a.log");
  std::ofstream(bad) << "hello\n";
  EXPECT_THROW(LogPlayer{bad}, io::LogFormatError);
  EXPECT_THROW((void)render_video({.log = bad, .out = temp_path("x.mp4")}), io::LogFormatError);
  fs::remove(bad);
  EXPECT_THROW(LogPlayer{temp_path("missing.log")}, io::LogFormatError);
}

TEST(RenderTrail, KeepsHalfASecondAndMarksGaps) {
  BallTrail trail(0.5);
  for (int i = 0; i <= 60; ++i) trail.add(i / 60.0, Vec2(0.01 * i, 0.0));
  ASSERT_FALSE(trail.points().empty());
  EXPECT_GE(trail.points().front().t_s, 0.5 - 1e-9);
  EXPECT_DOUBLE_EQ(trail.points().back().t_s, 1.0);
  trail.add(0.9, Vec2(5.0, 5.0));  // back in time: ignored
  EXPECT_DOUBLE_EQ(trail.points().back().pos_m.x(), 0.6);
  trail.add(1.1, std::nullopt);
  trail.add(1.2, Vec2(0.0, 0.0));
  EXPECT_TRUE(trail.points().back().after_gap);
  EXPECT_FALSE(trail.points()[trail.points().size() - 2].after_gap);
}

TEST(RenderMapping, TheFieldFitsBelowTheHeaderKeepingItsAspect) {
  FieldGeometry div_a;
  div_a.length_m = 12.0;
  div_a.width_m = 9.0;
  div_a.boundary_width_m = 0.3;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{720, 1280}, std::pair{640, 640}}) {
    const ImageMapping map = image_mapping(div_a, w, h);
    const Rect walled = div_a.walled_area();
    const Vec2 top_left = map.to_image({walled.min.x(), walled.max.y()});
    const Vec2 bottom_right = map.to_image({walled.max.x(), walled.min.y()});
    EXPECT_GE(top_left.x(), 0.0);
    EXPECT_GE(top_left.y(), map.header_px);
    EXPECT_LE(bottom_right.x(), w);
    EXPECT_LE(bottom_right.y(), h);
    // Up in the field is up in the image; one scale for both axes.
    EXPECT_LT(top_left.y(), bottom_right.y());
    EXPECT_NEAR((bottom_right.x() - top_left.x()) / (bottom_right.y() - top_left.y()),
                (walled.max.x() - walled.min.x()) / (walled.max.y() - walled.min.y()), 1e-9);
  }
}

}  // namespace
}  // namespace playmaker::app::render
