#include "playmaker/core/referee.h"

namespace playmaker {

std::string_view to_string(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::kHalt:
      return "HALT";
    case RefereeCommand::kStop:
      return "STOP";
    case RefereeCommand::kNormalStart:
      return "NORMAL_START";
    case RefereeCommand::kForceStart:
      return "FORCE_START";
    case RefereeCommand::kPrepareKickoffYellow:
      return "PREPARE_KICKOFF_YELLOW";
    case RefereeCommand::kPrepareKickoffBlue:
      return "PREPARE_KICKOFF_BLUE";
    case RefereeCommand::kPreparePenaltyYellow:
      return "PREPARE_PENALTY_YELLOW";
    case RefereeCommand::kPreparePenaltyBlue:
      return "PREPARE_PENALTY_BLUE";
    case RefereeCommand::kDirectFreeYellow:
      return "DIRECT_FREE_YELLOW";
    case RefereeCommand::kDirectFreeBlue:
      return "DIRECT_FREE_BLUE";
    case RefereeCommand::kIndirectFreeYellow:
      return "INDIRECT_FREE_YELLOW";
    case RefereeCommand::kIndirectFreeBlue:
      return "INDIRECT_FREE_BLUE";
    case RefereeCommand::kTimeoutYellow:
      return "TIMEOUT_YELLOW";
    case RefereeCommand::kTimeoutBlue:
      return "TIMEOUT_BLUE";
    case RefereeCommand::kGoalYellow:
      return "GOAL_YELLOW";
    case RefereeCommand::kGoalBlue:
      return "GOAL_BLUE";
    case RefereeCommand::kBallPlacementYellow:
      return "BALL_PLACEMENT_YELLOW";
    case RefereeCommand::kBallPlacementBlue:
      return "BALL_PLACEMENT_BLUE";
  }
  return "UNKNOWN";
}

std::string_view to_string(RefereeStage s) {
  switch (s) {
    case RefereeStage::kNormalFirstHalfPre:
      return "NORMAL_FIRST_HALF_PRE";
    case RefereeStage::kNormalFirstHalf:
      return "NORMAL_FIRST_HALF";
    case RefereeStage::kNormalHalfTime:
      return "NORMAL_HALF_TIME";
    case RefereeStage::kNormalSecondHalfPre:
      return "NORMAL_SECOND_HALF_PRE";
    case RefereeStage::kNormalSecondHalf:
      return "NORMAL_SECOND_HALF";
    case RefereeStage::kExtraTimeBreak:
      return "EXTRA_TIME_BREAK";
    case RefereeStage::kExtraFirstHalfPre:
      return "EXTRA_FIRST_HALF_PRE";
    case RefereeStage::kExtraFirstHalf:
      return "EXTRA_FIRST_HALF";
    case RefereeStage::kExtraHalfTime:
      return "EXTRA_HALF_TIME";
    case RefereeStage::kExtraSecondHalfPre:
      return "EXTRA_SECOND_HALF_PRE";
    case RefereeStage::kExtraSecondHalf:
      return "EXTRA_SECOND_HALF";
    case RefereeStage::kPenaltyShootoutBreak:
      return "PENALTY_SHOOTOUT_BREAK";
    case RefereeStage::kPenaltyShootout:
      return "PENALTY_SHOOTOUT";
    case RefereeStage::kPostGame:
      return "POST_GAME";
  }
  return "UNKNOWN";
}

}  // namespace playmaker
