# The play executor and the team's Strategy. Built only once the modules it needs exist (they are
# written side by side; until the tactics library lands, configuring must not break).
if(TARGET playmaker_tactics AND TARGET playmaker_play AND TARGET playmaker_world)
  playmaker_module(exec DEPS playmaker_tactics playmaker_play playmaker_world playmaker_core)
endif()
