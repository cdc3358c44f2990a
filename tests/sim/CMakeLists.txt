playmaker_test(sim LIBS playmaker_sim)
