#include "playmaker/io/grsim_link.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "grsim_packet.pb.h"

namespace playmaker::io {

void read(config::Node& n, GrSimConfig& c) {
  n.get("address", c.address);
  n.get("port", c.port, 1, 65535);
  n.get("team_yellow", c.team_yellow);
  n.finish();
  in_addr a{};
  if (inet_pton(AF_INET, c.address.c_str(), &a) != 1)
    throw n.error("address", fmt::format("'{}' is not an IPv4 address", c.address));
}

std::string encode_grsim_commands(const TeamCommands& commands, bool team_yellow, bool halt) {
  ssl::grSim_Packet packet;
  ssl::grSim_Commands* out = packet.mutable_commands();
  out->set_timestamp(commands.t_s);
  out->set_isteamyellow(team_yellow);
  for (const RobotCommand& c : commands.robots) {
    if (c.id < 0) continue;
    ssl::grSim_Robot_Command* r = out->add_robot_commands();
    r->set_id(static_cast<std::uint32_t>(c.id));
    r->set_wheelsspeed(false);
    const bool move = !halt && !c.halt && std::isfinite(c.vel_robot_mps.x()) &&
                      std::isfinite(c.vel_robot_mps.y()) && std::isfinite(c.angular_radps);
    r->set_veltangent(move ? static_cast<float>(c.vel_robot_mps.x()) : 0.0F);
    r->set_velnormal(move ? static_cast<float>(c.vel_robot_mps.y()) : 0.0F);
    r->set_velangular(move ? static_cast<float>(c.angular_radps) : 0.0F);
    const double kick_mps =
        move && std::isfinite(c.kick_speed_mps) && c.kick_speed_mps > 0.0 ? c.kick_speed_mps : 0.0;
    // A chip leaves at 45°: grSim takes the two components (kickspeedz >= 1 means a chip).
    const double along_mps = c.chip ? kick_mps * std::sqrt(0.5) : kick_mps;
    r->set_kickspeedx(static_cast<float>(along_mps));
    r->set_kickspeedz(static_cast<float>(c.chip ? along_mps : 0.0));
    r->set_spinner(move && c.dribbler > 0.0);
  }
  return packet.SerializeAsString();
}

std::optional<TeamCommands> decode_grsim_commands(std::span<const std::uint8_t> bytes,
                                                  bool* team_yellow, std::string* error) {
  ssl::grSim_Packet packet;
  if (!packet.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    if (error) *error = "not a complete grSim_Packet";
    return std::nullopt;
  }
  if (!packet.has_commands()) {
    if (error) *error = "grSim_Packet without commands";
    return std::nullopt;
  }
  const ssl::grSim_Commands& in = packet.commands();
  TeamCommands out;
  out.t_s = in.timestamp();
  out.team = in.isteamyellow() ? TeamColor::kYellow : TeamColor::kBlue;
  if (team_yellow) *team_yellow = in.isteamyellow();
  for (const auto& r : in.robot_commands()) {
    RobotCommand c;
    c.id = static_cast<int>(r.id());
    c.vel_robot_mps = {r.veltangent(), r.velnormal()};
    c.angular_radps = r.velangular();
    c.chip = r.kickspeedz() > 0.0F;
    c.kick_speed_mps = std::hypot(r.kickspeedx(), r.kickspeedz());
    c.dribbler = r.spinner() ? 1.0 : 0.0;
    out.robots.push_back(std::move(c));
  }
  return out;
}

GrSimLink::GrSimLink(GrSimConfig config, Logger log)
    : config_(std::move(config)), log_(std::move(log)) {
  in_addr a{};
  if (inet_pton(AF_INET, config_.address.c_str(), &a) != 1)
    throw std::runtime_error(fmt::format("grsim: '{}' is not an IPv4 address", config_.address));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
    throw std::runtime_error(fmt::format("grsim {}:{}: socket: {}", config_.address, config_.port,
                                         std::strerror(errno)));
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(config_.port));
  to.sin_addr = a;
  // Connected: send() needs no address, and a refused port shows up as an error, not silence.
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error(
        fmt::format("grsim {}:{}: connect: {}", config_.address, config_.port, std::strerror(err)));
  }
}

GrSimLink::~GrSimLink() {
  if (fd_ >= 0) ::close(fd_);
}

void GrSimLink::send(const TeamCommands& commands, bool halt) {
  const std::string bytes = encode_grsim_commands(commands, config_.team_yellow, halt);
  const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(bytes.size())) {
    ++stats_.packets_sent;
    if (reported_failure_)
      log_.info("io.grsim", "sending to {}:{} again", config_.address, config_.port);
    reported_failure_ = false;
    return;
  }
  // ECONNREFUSED: grSim is not (yet) listening. Reported once; the next frame tries again.
  ++stats_.send_failures;
  if (!reported_failure_)
    log_.warn("io.grsim", "send to {}:{} failed: {}", config_.address, config_.port,
              n < 0 ? std::strerror(errno) : "short write");
  reported_failure_ = true;
}

}  // namespace playmaker::io
