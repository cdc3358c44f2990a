playmaker_test(play LIBS playmaker_play)
