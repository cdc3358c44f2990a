// `playmaker sim --log` (issue 15): a recorded simulated game reads back record for record, its
// vision records decode with our SSL-Vision decoder into the detections the controllers got, its
// referee records into the messages, and every controller tick left a frame record.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "frame_record.h"
#include "harness.h"
#include "playmaker/io/log_recorder.h"
#include "playmaker/io/referee_codec.h"
#include "playmaker/io/ssl_log.h"
#include "playmaker/vision/ssl_vision_codec.h"
#include "support/scenario_setup.h"

namespace playmaker::scenarios {
namespace {

// The tracked world in a frame record to the record's precision (mm, cm, 0.01 rad): what the
// deltas of positions from record to record add up to.
void expect_world(const app::RecordedFrame& f, const world::World& w, std::size_t record) {
  ASSERT_EQ(f.us.size(), w.us.size());
  for (std::size_t i = 0; i < w.us.size(); ++i) {
    EXPECT_EQ(f.us[i].id, w.us[i].id);
    EXPECT_LE((f.us[i].pos_m - w.us[i].pose.pos_m).norm(), 0.75e-3) << record;
    EXPECT_LE(std::abs(f.us[i].theta_rad - w.us[i].pose.theta_rad), 0.0051) << record;
  }
  ASSERT_EQ(f.them.size(), w.them.size());
  for (std::size_t i = 0; i < w.them.size(); ++i)
    EXPECT_LE((f.them[i].pos_m - w.them[i].pose.pos_m).norm(), 7.5e-3) << record;
  ASSERT_EQ(f.ball_m.has_value(), w.ball.valid) << record;
  if (f.ball_m) {
    EXPECT_LE((*f.ball_m - w.ball.pos_m).norm(), 0.75e-3) << record;
  }
  EXPECT_NEAR(f.world_t_s, w.t_s, 1e-6);
}

TEST(Recording, AGameReadsBackAsTheControllersSawIt) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("playmaker-recording-" + std::to_string(::getpid()) + ".log.gz");
  const app::AppConfig config = default_app_config();
  std::vector<DetectionFrame> frames_given;
  std::vector<RefereeMessage> referee_given;
  int steps = 0;
  std::vector<world::World> blue_worlds;  // what blue's controller saw, every step
  const play::Playbook book = playbook_from_file("plays/main.plb");
  {
    app::Harness h(config, {.seed = 5});
    app::place_match_formation(h, 5);
    h.add_team(app::match_team(h, TeamColor::kBlue, 5), book);
    h.add_team(app::match_team(h, TeamColor::kYellow, 5), book);
    io::LogRecorder recorder(path);
    h.record_to(&recorder);
    for (; steps < 240; ++steps) {
      h.step();
      const app::TickInput in = h.last_input();
      frames_given.insert(frames_given.end(), in.frames.begin(), in.frames.end());
      blue_worlds.push_back(h.world(TeamColor::kBlue));
      referee_given.insert(referee_given.end(), in.referee.begin(), in.referee.end());
    }
    recorder.sync();
    EXPECT_EQ(recorder.dropped(), 0u);
    EXPECT_TRUE(recorder.error().empty()) << recorder.error();
  }

  io::LogReader reader(path);
  vision::SslVisionDecoder decoder;
  app::FrameRecordDecoder frames;
  std::size_t vision = 0, referee = 0, ours = 0, geometry = 0, paths = 0;
  std::int64_t last_ns = -1;
  while (auto r = reader.next()) {
    EXPECT_GE(r->timestamp_ns, last_ns);  // in the order they happened
    last_ns = r->timestamp_ns;
    const auto bytes =
        std::span(reinterpret_cast<const std::uint8_t*>(r->payload.data()), r->payload.size());
    if (r->type == static_cast<std::int32_t>(io::LogMessageType::kVision2014)) {
      const auto packet = decoder.decode(r->payload);
      ASSERT_TRUE(packet) << "vision record " << vision;
      if (!packet->detection) {  // the field's geometry, every Harness::kGeometryPeriodS
        ASSERT_TRUE(packet->field);
        // Whole millimetres on the wire.
        EXPECT_NEAR(packet->field->length_m, config.field.length_m, 1e-9);
        EXPECT_NEAR(packet->field->width_m, config.field.width_m, 1e-9);
        EXPECT_NEAR(packet->field->defense_depth_m, config.field.defense_depth_m, 1e-9);
        ++geometry;
        continue;
      }
      ASSERT_LT(vision, frames_given.size());
      // Exactly: the controllers were given the frames as they read back from their packets.
      const DetectionFrame& got = *packet->detection;
      const DetectionFrame& want = frames_given[vision];
      EXPECT_TRUE(got == want) << "vision record " << vision;
      ++vision;
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kRefbox2013)) {
      ASSERT_LT(referee, referee_given.size());
      std::string error;
      const auto m = io::decode_referee(bytes, referee_given[referee].t_s, &error);
      ASSERT_TRUE(m) << error;
      EXPECT_EQ(m->command, referee_given[referee].command);
      EXPECT_EQ(m->command_counter, referee_given[referee].command_counter);
      ++referee;
    } else if (r->type == static_cast<std::int32_t>(io::LogMessageType::kPlaymakerFrame)) {
      const auto f = frames.decode(r->payload);
      ASSERT_TRUE(f);
      EXPECT_EQ(f->team, ours % 2 == 0 ? TeamColor::kBlue : TeamColor::kYellow);  // blue first
      EXPECT_NEAR(f->now_s, 1e-9 * static_cast<double>(r->timestamp_ns), 1e-9) << ours;
      // The first record of each team has its seed and every play's statistics.
      EXPECT_EQ(f->seed.has_value(), ours < 2);
      if (ours < 2) {
        EXPECT_EQ(f->plays.size(), book.entries.size());
      }
      // Once the first detections are through (the camera's latency), all five are tracked.
      if (ours >= 20) {
        EXPECT_EQ(f->us.size(), 5u) << "frame record " << ours;
      }
      for (const app::RecordedRobot& robot : f->us) paths += robot.path_m.empty() ? 0u : 1u;
      if (f->team == TeamColor::kBlue) expect_world(*f, blue_worlds[ours / 2], ours);
      ++ours;
    }
  }
  EXPECT_FALSE(reader.truncated());
  EXPECT_EQ(vision, frames_given.size());
  EXPECT_EQ(referee, referee_given.size());
  EXPECT_GT(referee, 0u);
  EXPECT_EQ(ours, 2u * static_cast<std::size_t>(steps));
  EXPECT_EQ(geometry, 1u);  // 4 s: the first step's
  EXPECT_GT(paths, 0u);     // robots planned paths, and the records have them
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace playmaker::scenarios
