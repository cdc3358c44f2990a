#include "controller.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <span>

#include "playmaker/io/command_gate.h"
#include "playmaker/motion/wheel_kinematics.h"
#include "playmaker/nav/obstacles.h"
#include "playmaker/tactics/tactics_config.h"

namespace playmaker::app {

Controller::Controller(const AppConfig& config, play::Playbook playbook, Logger log,
                       std::uint64_t seed)
    : config_(config),
      log_(std::move(log)),
      world_model_(config.world, config.field, config.team, config.robot, log_),
      strategy_(config.strategy, std::move(playbook), config.tactics, log_, seed),
      motion_(config.robot, config.motion),
      seed_(seed),
      last_seen_s_(config.team.robot_ids.size(), -1e9),
      unseen_reported_(config.team.robot_ids.size(), false) {
  last_commands_.team = config.team.color;
}

void Controller::set_tactics_config(const tactics::TacticsConfig& tactics) {
  config_.tactics = tactics;
  strategy_.set_tactics_config(tactics);
}

void Controller::set_field(const FieldGeometry& field) {
  config_.field = field;
  world_model_.set_field(field);
}

void Controller::set_tactic(int robot_id, std::unique_ptr<tactics::Tactic> tactic, int role_index) {
  std::erase_if(set_tactics_, [&](const SetTactic& t) { return t.robot_id == robot_id; });
  if (tactic) set_tactics_.push_back({robot_id, role_index, std::move(tactic), std::nullopt});
  set_tactic_roles_.clear();
  for (const SetTactic& t : set_tactics_) {
    if (t.role_index < 0) continue;  // outside the play, as the goalie is
    const auto role = static_cast<std::size_t>(t.role_index);
    if (set_tactic_roles_.size() <= role) set_tactic_roles_.resize(role + 1, -1);
    set_tactic_roles_[role] = t.robot_id;
  }
}

const tactics::Result* Controller::tactic_result(int robot_id) const {
  for (const SetTactic& t : set_tactics_)
    if (t.robot_id == robot_id && t.last) return &*t.last;
  return nullptr;
}

const TeamCommands& Controller::tick(const TickInput& input) {
  try {
    return tick_unguarded(input);
  } catch (const std::exception& e) {
    log_.error("controller", "frame at {:.3f} s: {}; every robot stops", input.now_s, e.what());
  } catch (...) {
    log_.error("controller", "frame at {:.3f} s: unknown error; every robot stops", input.now_s);
  }
  last_commands_ = stopped_team(config_.team.color, config_.team.robot_ids, input.now_s);
  return last_commands_;
}

const TeamCommands& Controller::tick_unguarded(const TickInput& input) {
  world::WorldInput in;
  in.now_s = input.now_s;
  in.frames = input.frames;
  in.referee = input.referee;
  in.legacy_referee = input.legacy_referee;
  in.last_commands = have_commands_ ? &last_commands_ : nullptr;
  world_ = world_model_.update(in);
  trace_.referee_halt = world_.game.phase == world::GamePhase::kHalt;

  note_fresh_vision(input);
  const std::vector<int>& ids = config_.team.robot_ids;
  for (const DetectionFrame& f : input.frames) {
    if (!std::isfinite(f.t_capture_s)) continue;
    const double capture_s = std::min(f.t_capture_s, input.now_s);
    newest_capture_s_ = std::max(newest_capture_s_.value_or(capture_s), capture_s);
  }
  trace_.vision_age_s.reset();
  if (newest_capture_s_) trace_.vision_age_s = input.now_s - *newest_capture_s_;

  trace_.unseen_ids.clear();
  // The team watchdog: with none of our robots seen, the world is a guess, so nobody moves.
  trace_.vision_stale = input.now_s - last_fresh_s_ > config_.loop.vision_timeout_s;
  if (trace_.vision_stale) {
    if (!stale_reported_ && seen_frame_) {
      log_.error("controller", "none of our robots seen for {:.2f} s: every robot stops",
                 input.now_s - last_fresh_s_);
      stale_reported_ = true;
    }
    last_commands_ = stopped_team(config_.team.color, ids, input.now_s);
    trace_.robots.clear();
    trace_.unseen_ids = ids;
    have_commands_ = true;
    return last_commands_;
  }
  if (stale_reported_) log_.warn("controller", "our robots are seen again");
  stale_reported_ = false;

  const exec::StrategyOutput& out = strategy_.update(world_);
  trace_.play = out.play;
  trace_.step = out.step;

  // Every configured robot gets a command every frame: one that is tracked and seen within
  // vision_timeout_s runs its tactic, any other is halted (never left on its last command).
  // Built in place over last frame's commands (the world model has read them above): one slot per
  // configured robot, whose storage is reused.
  TeamCommands& cmds = last_commands_;
  cmds.team = config_.team.color;
  cmds.t_s = input.now_s;
  cmds.robots.resize(ids.size());
  std::size_t traced = 0;  // trace_.robots filled so far
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const world::RobotState* robot = world_.find_us(ids[i]);
    const bool seen =
        robot != nullptr && input.now_s - last_seen_s_[i] <= config_.loop.vision_timeout_s;
    if (!seen) {
      if (!unseen_reported_[i] && seen_frame_)
        log_.warn("controller", "robot {} not seen for {:.2f} s: it stops", ids[i],
                  input.now_s - last_seen_s_[i]);
      unseen_reported_[i] = true;
      cmds.robots[i] = io::halted_command(ids[i]);
      trace_.unseen_ids.push_back(ids[i]);
      continue;
    }
    if (unseen_reported_[i]) log_.info("controller", "robot {} seen again", ids[i]);
    unseen_reported_[i] = false;
    RobotTrace& rt = next_trace_slot(traced++);
    const tactics::Intent intent = robot_intent(*robot, out, rt);
    drive(*robot, intent, rt, cmds.robots[i]);
  }
  trace_.robots.resize(traced);
  have_commands_ = true;
  return cmds;
}

void Controller::note_fresh_vision(const TickInput& input) {
  const std::vector<int>& ids = config_.team.robot_ids;
  // Fresh vision is an accepted detection of our robots in this frame's camera frames, not just
  // any frame: a camera that sends empty frames keeps nobody moving.
  // A robot's time is its latest detection's capture time (on the loop's clock), so that the
  // watchdog trips vision_timeout_s after the camera last saw it, not a frame later; never later
  // than now, so that a camera whose clock runs ahead cannot keep a robot fresh.
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const world::RobotState* r = world_.find_us(ids[i]);
    if (r == nullptr || !r->visible) continue;
    double seen_s = -1e9;
    for (const DetectionFrame& f : input.frames) {
      if (!std::isfinite(f.t_capture_s)) continue;
      const auto& dets = config_.team.color == TeamColor::kBlue ? f.robots_blue : f.robots_yellow;
      for (const RobotDetection& d : dets)
        if (d.id == ids[i]) seen_s = std::max(seen_s, std::min(f.t_capture_s, input.now_s));
    }
    if (seen_s <= last_seen_s_[i]) continue;
    last_seen_s_[i] = seen_s;
    last_fresh_s_ = std::max(last_fresh_s_, seen_s);
    seen_frame_ = true;
  }
}

RobotTrace& Controller::next_trace_slot(std::size_t index) {
  // A slot kept from the last frame, its string's storage reused.
  if (index == trace_.robots.size()) trace_.robots.emplace_back();
  RobotTrace& rt = trace_.robots[index];
  std::string tactic_name = std::move(rt.tactic);
  tactic_name.clear();
  tactic_name.reserve(exec::kTacticNameReserve);
  std::vector<Vec2> path = std::move(rt.path_m);
  path.clear();
  path.reserve(kTracePathPoints);
  rt = RobotTrace{};
  rt.tactic = std::move(tactic_name);
  rt.path_m = std::move(path);
  return rt;
}

tactics::Intent Controller::robot_intent(const world::RobotState& robot,
                                         const exec::StrategyOutput& out, RobotTrace& rt) {
  rt.id = robot.id;
  tactics::Intent intent;  // kStop unless the strategy says otherwise
  if (const exec::RobotOutput* o = out.find(robot.id)) {
    intent = o->intent;
    rt.tactic = o->tactic;
    rt.role_index = o->role_index;
    rt.job = o->job;
    rt.opportunist = o->opportunist;
    rt.held = o->held;
    rt.status = o->status;
  }
  for (SetTactic& t : set_tactics_) {
    if (t.robot_id != robot.id) continue;
    const tactics::Context ctx{world_, config_.tactics, set_tactic_roles_, {}, t.role_index};
    t.last = t.tactic->run(ctx, robot);
    intent = t.last->intent;
    rt.tactic = t.tactic->name();
    rt.role_index = t.role_index;
  }
  rt.intent = intent;
  return intent;
}

void Controller::build_plan_request(const world::RobotState& robot, const tactics::Intent& intent,
                                    nav::PlanRequest& req) const {
  const nav::ObstacleConfig& oc = config_.nav.obstacles;
  req.start_m = robot.pose.pos_m;
  req.goal_m = intent.target.pos_m;
  req.start_vel_mps = robot.vel_mps;
  req.robot_radius_m = config_.robot.radius_m;
  req.circles.clear();
  req.rects.clear();
  // The goalie going to a point of its own defense area ignores its team mates: they never enter
  // the area, and a straight path between two points of it stays inside, while their grown
  // circles (body, speed margin) closed the goal line and the planner's detour took the goalie
  // out of its area (seeded matches: ~1000 frames a match outside it).
  const bool goalie_in_area = intent.may_enter_our_defense_area &&
                              world_.field.our_defense_area().contains(intent.target.pos_m, 1e-6);
  for (const auto* team : {&world_.us, &world_.them}) {
    for (const world::RobotState& other : *team) {
      if (team == &world_.us && (other.id == robot.id || goalie_in_area)) continue;
      req.circles.push_back(
          nav::robot_obstacle(other.pose.pos_m, other.vel_mps, config_.robot.radius_m, oc));
    }
  }
  if (world_.ball.valid) {
    if (intent.ball_clearance_m > 0.0) {
      double clearance = intent.ball_clearance_m;
      // The goalie keeps its distance from the ball (STOP, their restart) only as far as it can
      // inside its area: with the ball near our goal the whole area can be within 0.5 m of it,
      // and the planner's moved goal walked the goalie out (seeded matches: the goalie outside
      // its area after every goal, the ball still in our net).
      if (goalie_in_area) {
        const Circle ball = nav::ball_obstacle(world_.ball.pos_m, oc);
        const double room =
            (intent.target.pos_m - world_.ball.pos_m).norm() - config_.robot.radius_m - 0.01;
        clearance = std::min(clearance, std::max(ball.radius_m, room));
      }
      req.circles.push_back({world_.ball.pos_m, clearance});
      // Their placement: the segment from the ball to the target too, as a chain of circles (the
      // planner knows circles and boxes), 0.1 m apart: the chain's waist is within 2.5 mm of
      // the clearance.
      const world::GameState& g = world_.game;
      if (g.phase == world::GamePhase::kBallPlacement && g.restart_owner == world::Side::kThem &&
          g.placement_target_m && !goalie_in_area) {
        const Vec2 d = *g.placement_target_m - world_.ball.pos_m;
        const int n = std::min(100, static_cast<int>(std::ceil(d.norm() / 0.1)));
        for (int k = 1; k <= n; ++k)
          req.circles.push_back({world_.ball.pos_m + d * (static_cast<double>(k) / n), clearance});
      }
    } else if (intent.avoid_ball) {
      req.circles.push_back(nav::ball_obstacle(world_.ball.pos_m, oc));
    }
  }
  nav::FieldRules rules;
  rules.is_goalie = intent.may_enter_our_defense_area;
  nav::add_field_obstacles(world_.field, rules, oc, req);
}

void Controller::build_regions(const world::RobotState& robot, const tactics::Intent& intent) {
  // Every robot near enough to reach this frame or the next: never run into one faster than we
  // can brake to touching (seeded matches: a robot arriving at 0.9 m/s beside a team mate that
  // stood at the edge of our area pushed it in). The goalie in its area ignores its team mates,
  // as navigation does.
  keep_off_.clear();
  const double contact = 2.0 * config_.robot.radius_m;
  for (const auto* team : {&world_.us, &world_.them}) {
    for (const world::RobotState& other : *team) {
      if (team == &world_.us && (other.id == robot.id || intent.may_enter_our_defense_area))
        continue;
      if ((other.pose.pos_m - robot.pose.pos_m).norm() > kKeepOffRange_m) continue;
      keep_off_.push_back({other.pose.pos_m, contact});
    }
  }
  // Field robots keep their bodies out of both defense areas (ours reaching back past the goal
  // line, as navigation's); the goalie keeps its centre a centimetre inside its own area. Whatever
  // the planner's path, the motion layer then never carries a centre across.
  const FieldGeometry& f = world_.field;
  keep_out_.clear();
  if (intent.may_enter_our_defense_area) {
    keep_in_ = f.our_defense_area().grown(-kGoalieKeepInMargin_m);
    return;
  }
  // Ours first: drive() limits the turn rate near it alone.
  keep_out_.push_back(nav::our_defense_keep_out(f, config_.robot.radius_m));
  keep_out_.push_back(nav::their_defense_keep_out(f, config_.robot.radius_m));
}

void Controller::drive(const world::RobotState& robot, const tactics::Intent& intent,
                       RobotTrace& trace, RobotCommand& cmd) {
  build_regions(robot, intent);
  const bool goalie = intent.may_enter_our_defense_area;
  // The regions of build_regions, for the modes that move (kStop only brakes).
  const std::span<const Rect> keep_out = goalie ? std::span<const Rect>() : keep_out_;
  const std::optional<Rect> keep_in = goalie ? std::optional<Rect>(keep_in_) : std::nullopt;
  motion::MotionInput in;
  in.pose_attack = robot.pose;
  in.vel_attack_mps = robot.vel_mps;
  in.angular_radps = robot.angular_radps;
  in.dt_s = config_.loop.frame_period_s;
  in.target_attack = robot.pose;  // kStop: brake where it is
  // A fresh command, keeping the slot's wheel-speed storage.
  std::vector<double> wheels = std::move(cmd.wheel_speeds_radps);
  wheels.clear();
  cmd = RobotCommand{};
  cmd.wheel_speeds_radps = std::move(wheels);
  switch (intent.mode) {
    case tactics::Intent::Mode::kStop:
      motion_.update(in, motion_out_);
      cmd = motion_out_.command;
      break;
    case tactics::Intent::Mode::kVelocity: {
      const double vmax = std::min(config_.robot.max_speed_mps,
                                   intent.max_speed_mps > 0.0 ? intent.max_speed_mps : 1e9);
      const Vec2 v = motion::limit_to_regions(
          robot.pose.pos_m, intent.vel_mps,
          {.keep_out_attack = keep_out,
           .keep_in_attack = keep_in,
           .keep_off_attack = keep_off_,
           .max_speed_mps = vmax,
           .brake_accel_mps2 = config_.robot.max_accel_mps2 * config_.motion.region_brake_fraction,
           .dt_s = in.dt_s});
      cmd.vel_robot_mps = field_to_robot_vector(robot.pose, v);
      cmd.angular_radps = intent.angular_radps;
      break;
    }
    case tactics::Intent::Mode::kPosition: {
      auto [it, inserted] = planners_.try_emplace(
          robot.id, config_.nav.errt, seed_ * 131 + static_cast<std::uint64_t>(robot.id));
      build_plan_request(robot, intent, request_);
      it->second.plan(request_, plan_);
      trace.plan = plan_.status;
      trace.waypoint_m = plan_.waypoints.size() >= 2 ? plan_.waypoints[1] : robot.pose.pos_m;
      if (plan_.waypoints.size() >= 2) {
        const auto n =
            static_cast<std::ptrdiff_t>(std::min(plan_.waypoints.size() - 1, kTracePathPoints));
        trace.path_m.assign(plan_.waypoints.begin() + 1, plan_.waypoints.begin() + 1 + n);
      }
      in.target_attack = {plan_.found ? plan_.goal_m : plan_.waypoints.back(),
                          intent.target.theta_rad};
      // The arrival velocity only where the path reaches the tactic's own target.
      in.target_vel_attack_mps =
          plan_.found && !plan_.goal_moved ? intent.target_vel_mps : Vec2(0.0, 0.0);
      in.waypoints = plan_.waypoints;
      in.keep_out_attack = keep_out;
      in.keep_in_attack = keep_in;
      in.keep_off_attack = keep_off_;
      // Our own area (build_regions puts it first), not theirs: MotionInput says why.
      in.turn_limited_near_attack = keep_out.first(std::min<std::size_t>(1, keep_out.size()));
      // STOP's 1.5 m/s or a tactic's own limit (none when 0).
      in.max_speed_mps = intent.max_speed_mps;
      motion_.update(in, motion_out_);
      cmd = motion_out_.command;
      break;
    }
  }
  cmd.id = robot.id;
  cmd.kick_speed_mps = intent.mode == tactics::Intent::Mode::kStop ? 0.0 : intent.kick_speed_mps;
  cmd.chip = intent.chip;
  cmd.dribbler = intent.mode == tactics::Intent::Mode::kStop ? 0.0 : intent.dribbler;
  if (cmd.wheel_speeds_radps.empty()) {
    motion::wheel_speeds(config_.robot, cmd.vel_robot_mps, cmd.angular_radps,
                         cmd.wheel_speeds_radps);
  }
}

}  // namespace playmaker::app
