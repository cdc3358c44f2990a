if(TARGET playmaker_exec)
  playmaker_test(exec LIBS playmaker_exec)
endif()
