playmaker_test(io LIBS playmaker_io)
