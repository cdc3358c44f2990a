// libFuzzer target for the YAML configuration (core/config.h Node and the read() function of every
// config struct): any text as one section, or as the whole top-level file (app::read_app_config).
// The section is named by a first line "# <section>" (a YAML comment, so the seeds are our own
// config files with that line on top); any other first byte picks one by its value. Loading must
// either succeed or throw config::ConfigError (never another exception, a crash or a hang) with a
// message and a line inside the text, and what loads must hold no NaN (a config struct compares
// equal to itself). The text is named config/fuzz.yaml in the source tree, so that a section given
// as a path (`field: fields/div_b.yaml`) reads our real files.
// Seeds: tools/fuzz/seeds/config/. Run by `tools/test --fuzz`.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "app_config.h"
#include "playmaker/core/camera_model.h"
#include "playmaker/core/config.h"
#include "playmaker/io/grsim_link.h"
#include "playmaker/io/referee_source.h"
#include "playmaker/io/ssl_vision_source.h"
#include "playmaker/io/udp_multicast.h"
#include "playmaker/play/adaptation.h"
#include "playmaker/sim_render/camera_renderer.h"
#include "playmaker/source_tree.h"
#include "playmaker/vision/vision_config.h"

namespace {

using playmaker::config::Node;

void check(bool ok) {
  if (!ok) std::abort();
}

// Reads a fresh T from `node`; NaN anywhere makes the struct unequal to itself.
template <typename T>
void read_section(Node& node) {
  T value;
  read(node, value);
  check(value == value);
}

void read_app(Node& node) {
  const auto c = playmaker::app::read_app_config(node);
  check(c.field == c.field && c.robot == c.robot && c.team == c.team && c.loop == c.loop &&
        c.world == c.world && c.strategy == c.strategy && c.nav == c.nav && c.motion == c.motion &&
        c.sim == c.sim && c.radio == c.radio && c.tactics == c.tactics);
}

using Reader = void (*)(Node&);
namespace app = playmaker::app;
namespace io = playmaker::io;
namespace sim = playmaker::sim;
namespace tactics = playmaker::tactics;
namespace world = playmaker::world;

// The sections, named as in config/playmaker.yaml where they appear there.
const std::pair<std::string_view, Reader> kSections[] = {
    {"app", read_app},
    {"field", read_section<playmaker::FieldGeometry>},
    {"robot", read_section<playmaker::RobotModel>},
    {"team", read_section<playmaker::TeamConfig>},
    {"camera_calibration", read_section<playmaker::CameraCalibration>},
    {"loop", read_section<app::LoopConfig>},
    {"nav", read_section<app::NavConfig>},
    {"world", read_section<world::WorldConfig>},
    {"strategy", read_section<playmaker::exec::StrategyConfig>},
    {"motion", read_section<playmaker::motion::MotionConfig>},
    {"sim", read_section<sim::SimConfig>},
    {"sim_camera", read_section<sim::CameraConfig>},
    {"render", read_section<sim::RenderConfig>},
    {"radio", read_section<io::RadioConfig>},
    {"ssl_vision", read_section<io::SslVisionSourceConfig>},
    {"game_controller", read_section<io::GameControllerConfig>},
    {"serial_referee", read_section<io::SerialRefereeConfig>},
    {"grsim", read_section<io::GrSimConfig>},
    {"multicast", read_section<io::MulticastConfig>},
    {"vision", read_section<playmaker::vision::VisionConfig>},
    {"adaptation", read_section<playmaker::play::AdaptationConfig>},
    {"common", read_section<tactics::CommonConfig>},
    {"shoot", read_section<tactics::ShootConfig>},
    {"pass", read_section<tactics::PassConfig>},
    {"receive", read_section<tactics::ReceiveConfig>},
    {"clear", read_section<tactics::ClearConfig>},
    {"capture", read_section<tactics::CaptureConfig>},
    {"dribble", read_section<tactics::DribbleConfig>},
    {"goalie", read_section<tactics::GoalieConfig>},
    {"defend", read_section<tactics::DefendConfig>},
    {"mark", read_section<tactics::MarkConfig>},
    {"position", read_section<tactics::PositionConfig>},
};

Reader pick(std::string_view text) {
  if (text.substr(0, 2) == "# ") {
    const std::string_view name = text.substr(2, text.find('\n') - 2);
    for (const auto& [section, reader] : kSections)
      if (section == name) return reader;
  }
  const auto first = text.empty() ? 0u : static_cast<unsigned char>(text[0]);
  return kSections[first % std::size(kSections)].second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::string kName = std::string(PLAYMAKER_SOURCE_DIR) + "/config/fuzz.yaml";
  try {
    Node root = Node::load_string(text, kName);
    pick(text)(root);
  } catch (const playmaker::config::ConfigError& e) {
    check(!e.message().empty() && !e.file().empty());
    check(e.line() >= 0 && e.column() >= 0);
    if (e.file() == kName) {
      std::size_t lines = 1;
      for (const char c : text) lines += c == '\n';
      // yaml-cpp marks the end of the text one line past the last newline.
      check(static_cast<std::size_t>(e.line()) <= lines + 1);
    }
  }
  return 0;
}
