// `playmaker sim --log` (issue 15): a recorded simulated game reads back record for record, its
// vision records decode with our SSL-Vision decoder into the detections the controllers got, its
// referee records into the messages, and every controller tick left a frame record.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/vision/ssl_vision_codec.h"
#include "playmaker_frame.pb.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

TEST(Recording, AGameReadsBackAsTheControllersSawIt) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("playmaker-recording-" + std::to_string(::getpid()) + ".log.gz");
  const app::AppConfig config = default_app_config();
  std::vector<DetectionFrame> frames_given;
  std::vector<RefereeMessage> referee_given;
  int steps = 0;
  {
    app::Harness h(config, {.seed = 5});
    app::place_match_formation(h, 5);
    const play::Playbook book = playbook_from_file("plays/main.plb");
    h.add_team(app::match_team(h, TeamColor::kBlue, 5), book);
    h.add_team(app::match_team(h, TeamColor::kYellow, 5), book);
    io::LogRecorder recorder(path);
    h.record_to(&recorder);
    for (; steps < 240; ++steps) {
      h.step();
      const app::TickInput in = h.last_input();
      frames_given.insert(frames_given.end(), in.frames.begin(), in.frames.end());
      referee_given.insert(referee_given.end(), in.referee.begin(), in.referee.end());
    }
    recorder.sync();
    EXPECT_EQ(recorder.dropped(), 0u);
    EXPECT_TRUE(recorder.error().empty()) << recorder.error();
  }

  io::LogReader reader(path);
  vision::SslVisionDecoder decoder;
  std::size_t vision = 0, referee = 0, ours = 0;
  std::int64_t last_ns = -1;
  while (auto r = reader.next()) {
    EXPECT_GE(r->timestamp_ns, last_ns);  // in the order they happened
    last_ns = r->timestamp_ns;
    const auto bytes =
        std::span(reinterpret_cast<const std::uint8_t*>(r->payload.data()), r->payload.size());
    if (r->type == static_cast<std::int32_t>(io::LogMessageType::kVision2014)) {
      ASSERT_LT(vision, frames_given.size());
      const auto packet = decoder.decode(r->payload);
      ASSERT_TRUE(packet && packet->detection) << "vision record " << vision;
      const DetectionFrame& got = *packet->detection;
      const DetectionFrame& want = frames_given[vision++];
      EXPECT_EQ(got.camera_id, want.camera_id);
      EXPECT_EQ(got.frame_number, want.frame_number);
      ASSERT_EQ(got.balls.size(), want.balls.size());
      for (std::size_t i = 0; i < got.balls.size(); ++i)
        EXPECT_LT((got.balls[i].pos_m - want.balls[i].pos_m).norm(), 1e-3);  // float mm
      for (const auto& [g, w] : {std::pair{&got.robots_blue, &want.robots_blue},
                                 std::pair{&got.robots_yellow, &want.robots_yellow}}) {
        ASSERT_EQ(g->size(), w->size());
        for (std::size_t i = 0; i < g->size(); ++i) {
          EXPECT_EQ((*g)[i].id, (*w)[i].id);
          EXPECT_LT(((*g)[i].pos_m - (*w)[i].pos_m).norm(), 1e-3);
          EXPECT_NEAR((*g)[i].orientation_rad, (*w)[i].orientation_rad, 1e-5);
        }
      }
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kRefbox2013)) {
      ASSERT_LT(referee, referee_given.size());
      std::string error;
      const auto m = io::decode_referee(bytes, referee_given[referee].t_s, &error);
      ASSERT_TRUE(m) << error;
      EXPECT_EQ(m->command, referee_given[referee].command);
      EXPECT_EQ(m->command_counter, referee_given[referee].command_counter);
      ++referee;
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) {
      playmaker::log::TeamFrame f;
      ASSERT_TRUE(f.ParseFromString(r->payload));
      EXPECT_EQ(f.team(), ours % 2 == 0 ? "blue" : "yellow");  // blue ticks first
      // Once the first detections are through (the camera's latency), all five are tracked.
      if (ours >= 20) {
        EXPECT_EQ(f.us_size(), 5) << "frame record " << ours;
      }
      ++ours;
    }
  }
  EXPECT_FALSE(reader.truncated());
  EXPECT_EQ(vision, frames_given.size());
  EXPECT_EQ(referee, referee_given.size());
  EXPECT_GT(referee, 0u);
  EXPECT_EQ(ours, 2u * static_cast<std::size_t>(steps));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace playmaker::scenarios
