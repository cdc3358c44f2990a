#include "playmaker/tactics/skills.h"

#include <algorithm>
#include <cmath>

namespace playmaker::tactics {
namespace {

Vec2 unit_or(const Vec2& v, const Vec2& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Vec2(v / n) : fallback;
}

double reach_m(const TacticsConfig& cfg) {
  return cfg.robot.front_distance_m + cfg.common.ball_radius_m;
}

// The kick direction nearest `dir` from which the robot can line up on a ball at `ball`: the
// contact point and the approach point behind it both inside `reachable` (where navigation lets
// the robot's centre go). Against a wall the line to the target can start outside the walls;
// then the ball is kicked into the wall at the nearest angle that can be reached, and comes off
// it, or along it. Of two equal deviations the one toward +x (their goal) wins. When nothing
// can be reached (the ball deep in a corner) `dir` is kept.
Vec2 reachable_dir(const Vec2& ball, const Vec2& dir, const Rect& reachable, double reach,
                   double approach) {
  auto ok = [&](const Vec2& d) {
    const Vec2 contact = ball - d * reach;
    return reachable.contains(contact) && reachable.contains(contact - d * approach);
  };
  if (ok(dir)) return dir;
  constexpr int kSteps = 36;  // 5 degrees
  const double base = angle_of(dir);
  for (int k = 1; k <= kSteps; ++k) {
    const Vec2 a = unit_vector(base + k * kPi / kSteps);
    const Vec2 b = unit_vector(base - k * kPi / kSteps);
    const bool oa = ok(a), ob = ok(b);
    if (oa && ob) return a.x() >= b.x() ? a : b;
    if (oa) return a;
    if (ob) return b;
  }
  return dir;
}

}  // namespace

Intent go_to_pose(const Pose2& target, const Vec2& target_vel_mps) {
  Intent i;
  i.mode = Intent::Mode::kPosition;
  i.target = target;
  i.target_vel_mps = target_vel_mps;
  return i;
}

bool at_pose(const world::RobotState& robot, const Pose2& target, double pos_tol_m,
             double heading_tol_rad) {
  if ((robot.pose.pos_m - target.pos_m).norm() > pos_tol_m) return false;
  return heading_tol_rad < 0.0 ||
         std::abs(angle_diff(target.theta_rad, robot.pose.theta_rad)) <= heading_tol_rad;
}

double facing(const Vec2& from_m, const Vec2& to_m) {
  const Vec2 d = to_m - from_m;
  return d.squaredNorm() > 1e-12 ? angle_of(d) : 0.0;
}

Vec2 contact_point(const Vec2& ball_m, const Vec2& dir, const TacticsConfig& cfg) {
  return ball_m - dir * reach_m(cfg);
}

bool ball_on_front(const world::RobotState& robot, const world::BallState& ball,
                   const TacticsConfig& cfg, double tolerance_m) {
  if (robot.has_ball) return true;
  if (!ball.valid) return false;
  const Vec2 front = robot.pose.pos_m + unit_vector(robot.pose.theta_rad) * reach_m(cfg);
  return (ball.pos_m - front).norm() <= tolerance_m;
}

BallSkill::Out BallSkill::run(const Context& ctx, const world::RobotState& robot,
                              const Vec2& target_m, const std::optional<KickOrder>& kick) {
  const TacticsConfig& cfg = ctx.config;
  const world::BallState& ball = ctx.world.ball;

  // Kick detection: shortly after the kicker was armed at the ball, the ball leaves fast along
  // the kick direction and away from us.
  if (!kicked_ && ctx.world.t_s <= armed_until_t_s_ && ball.valid) {
    const Vec2 away = ball.pos_m - robot.pose.pos_m;
    if (ball.vel_mps.dot(kick_dir_) > cfg.common.kick_detect_speed_mps &&
        ball.vel_mps.dot(away) > 0.0) {
      kicked_ = true;
      kicked_t_s_ = ctx.world.t_s;
    }
  }
  if (kicked_ && kick && kick->again_after_s >= 0.0 &&
      ctx.world.t_s >= kicked_t_s_ + kick->again_after_s)
    *this = BallSkill{};
  if (kicked_) {
    Out out;
    out.kicked = true;
    out.intent = go_to_pose(robot.pose);  // stay; the play moves on
    return out;
  }

  const Limits lim = limits_for(cfg, kick);
  const Lineup l = line_up(ctx, robot, target_m, lim);
  phase_ = next_phase(phase_, l, lim, cfg.capture);
  Out out = command_for(phase_, l, lim, robot, cfg, kick);
  const double now = ctx.world.t_s;
  // Held facing into a corner, or into a wall without a kick to make (a steal, a dribble's
  // capture) and stuck there, the ball not moving for capture.wall_back_out_after_s: back out
  // with it.
  const bool held_at_wall = phase_ == Phase::kHolding && l.wall_turned && !kick &&
                            ball.vel_mps.norm() <= cfg.common.ball_still_speed_mps;
  if (!held_at_wall) {
    held_at_wall_since_t_s_ = -1.0;
  } else if (held_at_wall_since_t_s_ < 0.0) {
    held_at_wall_since_t_s_ = now;
  }
  const bool stuck_at_wall = cfg.capture.wall_back_out && held_at_wall &&
                             now - held_at_wall_since_t_s_ >= cfg.capture.wall_back_out_after_s;
  if (phase_ == Phase::kHolding && (l.cornered || stuck_at_wall) && now >= backing_until_t_s_) {
    backing_until_t_s_ = now + cfg.capture.corner_back_out_s;
    back_dir_ = l.dir;
  }
  if (now < backing_until_t_s_) {
    // Out of the corner with the ball, facing into it, slowly enough for the dribbler.
    out = Out{};
    out.holding = true;
    out.intent = go_to_pose(
        {robot.pose.pos_m - back_dir_ * cfg.capture.corner_back_out_m, angle_of(back_dir_)});
    out.intent.avoid_ball = false;
    out.intent.dribbler = cfg.capture.dribbler;
    out.intent.max_speed_mps = cfg.capture.corner_back_out_speed_mps;
    return out;
  }
  // Never out of a kick run or off a held ball.
  const bool ball_moving = ball.vel_mps.norm() > cfg.common.ball_still_speed_mps;
  const std::optional<Intent> yield = out.committed || out.holding
                                          ? std::nullopt
                                          : wall_yield(l, lim, cfg.capture, now, ball_moving);
  if (yield) {
    out = Out{};
    out.intent = *yield;
    phase_ = Phase::kApproach;
    return out;
  }
  if (out.committed) {
    kick_dir_ = l.dir;
    armed_until_t_s_ = ctx.world.t_s + cfg.common.kick_detect_window_s;
  }
  return out;
}

std::optional<Intent> BallSkill::wall_yield(const Lineup& l, const Limits& lim,
                                            const CaptureConfig& cap, double now,
                                            bool ball_moving) {
  if (!l.jammed) {
    jammed_since_t_s_ = -1.0;
  } else if (jammed_since_t_s_ < 0.0) {
    jammed_since_t_s_ = now;
  }
  if (now >= yield_until_t_s_ && now >= contest_until_t_s_ && jammed_since_t_s_ >= 0.0 &&
      now - jammed_since_t_s_ >= cap.wall_yield_after_s) {
    yield_until_t_s_ = now + cap.wall_yield_s;
    contest_until_t_s_ = yield_until_t_s_ + cap.wall_yield_contest_s;
    jammed_since_t_s_ = -1.0;
  }
  // A ball that moves again is anyone's: the yield ends.
  if (ball_moving) yield_until_t_s_ = std::min(yield_until_t_s_, now);
  if (now >= yield_until_t_s_) return std::nullopt;
  Intent in =
      go_to_pose({l.contact_m - l.dir * (lim.approach_m + cap.wall_yield_back_m), l.dir_rad});
  in.avoid_ball = true;
  return in;
}

BallSkill::Limits BallSkill::limits_for(const TacticsConfig& cfg,
                                        const std::optional<KickOrder>& kick) {
  const CaptureConfig& cap = cfg.capture;
  Limits lim;
  lim.reach_m = reach_m(cfg);
  lim.approach_m = kick ? kick->approach_distance_m : cap.approach_distance_m;
  lim.aim_tolerance_rad =
      kick ? kick->aim_tolerance_rad : cap.aim_tolerance_scale * cfg.common.heading_tolerance_rad;
  lim.lateral_tolerance_m = kick ? kick->lateral_tolerance_m : cap.lateral_tolerance_m;
  lim.abort_heading_rad = kick ? kick->abort_heading_rad : cap.abort_heading_rad;
  lim.abort_lateral_m = kick ? kick->abort_lateral_m : cap.abort_lateral_m;
  lim.kick = kick.has_value();
  return lim;
}

BallSkill::Lineup BallSkill::line_up(const Context& ctx, const world::RobotState& robot,
                                     const Vec2& target_m, const Limits& lim) {
  const TacticsConfig& cfg = ctx.config;
  const world::BallState& ball = ctx.world.ball;
  const double reach = lim.reach_m;
  Lineup l;
  l.ball_now_m = ball.pos_m;
  // The ball where we will meet it: a far rolling ball at its interception point, a near one a
  // little ahead of where it is now.
  l.ball_m = ball.pos_m;
  const double speed = ball.vel_mps.norm();
  if (speed > cfg.common.ball_still_speed_mps) {
    if ((ball.pos_m - robot.pose.pos_m).norm() > reach + cfg.capture.intercept_beyond_m) {
      l.ball_m = intercept_ball(robot, ball.pos_m, ball.vel_mps, cfg.common.ball_rolling_decel_mps2,
                                cfg.robot, ctx.world.field.walled_area(), reach,
                                cfg.common.ball_still_speed_mps)
                     .ball_m;
    } else {
      l.ball_m = ball.pos_m + ball.vel_mps * cfg.capture.lead_time_s;
    }
  }
  const Rect reachable =
      ctx.world.field.walled_area().grown(-(cfg.robot.radius_m + cfg.common.wall_clearance_m));
  Vec2 want = unit_or(target_m - l.ball_m, unit_vector(robot.pose.theta_rad));
  const CaptureConfig& cap = cfg.capture;
  if (!lim.kick && cap.meet_coming_ball_mps > 0.0 && speed > cap.meet_coming_ball_mps) {
    // Rolling at us: meet it facing it rather than go around it.
    const Vec2 along = ball.vel_mps / speed;
    const Vec2 rel = robot.pose.pos_m - ball.pos_m;
    if (rel.dot(along) > 0.0 && std::abs(cross(along, rel)) < cfg.robot.radius_m + reach)
      want = -along;
  }
  l.cornered = (l.ball_m.x() > reachable.max.x() || l.ball_m.x() < reachable.min.x()) &&
               (l.ball_m.y() > reachable.max.y() || l.ball_m.y() < reachable.min.y());
  l.dir = l.cornered ? unit_or(l.ball_m - reachable.clamp(l.ball_m), want)
                     : reachable_dir(l.ball_m, want, reachable, reach, lim.approach_m);
  l.dir_rad = angle_of(l.dir);
  l.contact_m = l.ball_m - l.dir * reach;
  const Vec2 rel = robot.pose.pos_m - l.ball_m;
  l.along_m = rel.dot(l.dir);
  l.lateral_m = std::abs(cross(l.dir, rel));
  l.heading_err_rad = std::abs(angle_diff(l.dir_rad, robot.pose.theta_rad));
  l.holding = ball_on_front(robot, ball, cfg, cfg.capture.on_front_tolerance_m);
  // Before the referee lets us play the ball (a kickoff or penalty not yet started, their
  // restart, STOP), wait behind it, lined up, without touching it.
  l.may_touch = ctx.world.game.we_may_touch_ball();
  // On a wall: the contact line is not the one wanted (the wall turned it), with the ball still.
  l.wall_turned = !l.cornered && l.dir.dot(want) < 1.0 - 1e-9;
  if (cap.wall_yield_s > 0.0 && l.wall_turned && speed <= cfg.common.ball_still_speed_mps) {
    const double ours = (robot.pose.pos_m - l.ball_m).norm();
    const double body = 2.0 * cfg.robot.radius_m + cap.wall_yield_gap_m;
    for (const world::RobotState& o : ctx.world.them) {
      if ((o.pose.pos_m - l.contact_m).norm() < body && (o.pose.pos_m - l.ball_m).norm() < ours) {
        l.jammed = true;
        break;
      }
    }
  }
  return l;
}

BallSkill::Phase BallSkill::next_phase(Phase now, const Lineup& l, const Limits& lim,
                                       const CaptureConfig& cap) {
  if (!l.may_touch) return Phase::kApproach;
  if (l.holding) return Phase::kHolding;
  const double reach = lim.reach_m;
  const double approach = lim.approach_m;
  if (now == Phase::kHolding) now = Phase::kFinal;  // lost it: try the final run again
  if (now == Phase::kApproach) {
    if (l.lateral_m < cap.final_entry_tolerance_scale * lim.lateral_tolerance_m &&
        l.heading_err_rad < cap.final_entry_tolerance_scale * lim.aim_tolerance_rad &&
        l.along_m < -reach + cap.final_entry_past_contact_m &&
        l.along_m > -(reach + approach + cap.final_entry_slack_m))
      return Phase::kFinal;
  } else if (now == Phase::kFinal) {
    if (l.lateral_m > lim.abort_lateral_m || l.heading_err_rad > lim.abort_heading_rad ||
        l.along_m > -cap.final_abort_reach_fraction * reach ||
        l.along_m < -(reach + approach + cap.final_abort_slack_m))
      return Phase::kApproach;
  }
  return now;
}

BallSkill::Out BallSkill::command_for(Phase phase, const Lineup& l, const Limits& lim,
                                      const world::RobotState& robot, const TacticsConfig& cfg,
                                      const std::optional<KickOrder>& kick) {
  const CaptureConfig& cap = cfg.capture;
  const Vec2& dir = l.dir;
  const double dir_rad = l.dir_rad;
  const double reach = lim.reach_m;
  const double aim_tol = lim.aim_tolerance_rad;
  const double lat_tol = lim.lateral_tolerance_m;
  Out out;
  Intent& in = out.intent;
  bool armed = false;
  switch (phase) {
    case Phase::kApproach: {
      in = go_to_pose({l.contact_m - dir * lim.approach_m, dir_rad});
      in.avoid_ball = true;
      break;
    }
    case Phase::kFinal: {
      armed =
          kick.has_value() && !l.cornered && l.heading_err_rad < aim_tol && l.lateral_m < lat_tol;
      if (armed) {
        // Through the ball: the kicker fires on contact.
        in = go_to_pose({l.ball_m + dir * cap.kick_through_m, dir_rad}, dir * kick->run_speed_mps);
        in.max_speed_mps = kick->run_speed_mps;
      } else {
        // Onto the dribbler, gently.
        in = go_to_pose({l.contact_m + dir * cap.push_past_contact_m, dir_rad});
        in.max_speed_mps = cap.final_approach_speed_mps;
      }
      in.avoid_ball = false;
      in.dribbler = cap.dribbler;
      break;
    }
    case Phase::kHolding: {
      out.holding = true;
      const double step_rad = cfg.dribble.held_turn_step_rad;
      const double err = angle_diff(dir_rad, robot.pose.theta_rad);
      const double step = std::clamp(err, -step_rad, step_rad);
      const double heading = robot.pose.theta_rad + step;
      // Turn about the ball, not about the robot's centre.
      in = go_to_pose({l.ball_now_m - unit_vector(heading) * reach, heading});
      in.avoid_ball = false;
      in.dribbler = cap.dribbler;
      armed = kick.has_value() && std::abs(err) < aim_tol;
      if (armed) {
        in.target.pos_m = l.ball_now_m + dir * cap.kick_through_m;
        in.target_vel_mps = dir * kick->run_speed_mps;
        in.max_speed_mps = kick->run_speed_mps;
      }
      break;
    }
  }
  if (armed) {
    in.kick_speed_mps = kick->speed_mps;
    in.chip = kick->chip;
    out.committed = true;
  }
  return out;
}

Intent dribble_to(const Context& ctx, const world::RobotState& robot, const Pose2& target) {
  Intent in = go_to_pose(target);
  in.avoid_ball = false;
  in.dribbler = ctx.config.dribble.dribbler;
  in.max_speed_mps = ctx.config.dribble.max_speed_mps;
  // Keep turns slow enough for the dribbler (dribble.held_turn_step_rad says why).
  const double step_rad = ctx.config.dribble.held_turn_step_rad;
  const double err = angle_diff(target.theta_rad, robot.pose.theta_rad);
  in.target.theta_rad = robot.pose.theta_rad + std::clamp(err, -step_rad, step_rad);
  return in;
}

ReceiveOut receive_ball(const Context& ctx, const world::RobotState& robot,
                        const std::optional<Vec2>& kick_at, double kick_speed_mps) {
  const TacticsConfig& cfg = ctx.config;
  const world::BallState& ball = ctx.world.ball;
  const double reach = reach_m(cfg);
  ReceiveOut out;
  out.received = ball_on_front(robot, ball, cfg, cfg.receive.received_distance_m);
  out.meet =
      intercept_ball(robot, ball.pos_m, ball.vel_mps, cfg.common.ball_rolling_decel_mps2, cfg.robot,
                     ctx.world.field.walled_area(), reach, cfg.common.ball_still_speed_mps);
  double heading = facing(out.meet.robot_m, out.meet.ball_m);
  if (ball.vel_mps.norm() > cfg.common.ball_still_speed_mps) heading = angle_of(-ball.vel_mps);
  Vec2 centre = out.meet.robot_m;
  if (kick_at) {
    // Face the target, unless the ball would then come in from the side or behind: then face
    // halfway between the ball and the target.
    const double to_target = facing(out.meet.ball_m, *kick_at);
    if (std::abs(angle_diff(to_target, heading)) > cfg.receive.deflect_max_turn_rad)
      heading = angle_of(unit_vector(to_target) + unit_vector(heading));
    else
      heading = to_target;
    centre = out.meet.ball_m - unit_vector(heading) * reach;
  }
  // Our chip in the air (the world model's flight): wait for it facing it, the front just past
  // its landing (receive.chip_meet_after_landing_m), not on the line the camera shows.
  if (ball.chip_landing_m && ball.vel_mps.norm() > 1e-6) {
    const Vec2 dir = ball.vel_mps.normalized();
    heading = angle_of(-dir);
    centre = *ball.chip_landing_m + dir * (cfg.receive.chip_meet_after_landing_m + reach);
  }
  out.intent = go_to_pose({centre, heading});
  out.intent.avoid_ball = false;
  out.intent.dribbler = cfg.receive.dribbler;
  if (kick_at) out.intent.kick_speed_mps = kick_speed_mps;
  return out;
}

double time_to_ball_s(const Context& ctx, const world::RobotState& robot, const Vec2& target_m) {
  const TacticsConfig& cfg = ctx.config;
  const world::BallState& ball = ctx.world.ball;
  const double reach = reach_m(cfg);
  const Interception meet =
      intercept_ball(robot, ball.pos_m, ball.vel_mps, cfg.common.ball_rolling_decel_mps2, cfg.robot,
                     ctx.world.field.walled_area(), reach, cfg.common.ball_still_speed_mps);
  const Vec2 dir = unit_or(target_m - meet.ball_m, {1.0, 0.0});
  const Pose2 contact{meet.ball_m - dir * reach, angle_of(dir)};
  double t = std::max(meet.t_s, time_to_reach_s(robot, contact, cfg.robot));
  // On the wrong side of the ball the robot has to go around it: about half a circle of radius
  // `reach` plus the approach, at full speed.
  if ((robot.pose.pos_m - meet.ball_m).dot(dir) > 0.0)
    t += (kPi * reach + cfg.capture.approach_distance_m) / cfg.robot.max_speed_mps;
  return t;
}

}  // namespace playmaker::tactics
