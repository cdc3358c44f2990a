# The play executor and the team's Strategy.
playmaker_module(exec DEPS playmaker_tactics playmaker_play playmaker_world playmaker_core)
