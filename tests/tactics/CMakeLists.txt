playmaker_test(tactics LIBS playmaker_tactics)
