playmaker_test(exec LIBS playmaker_exec)
