playmaker_test(app LIBS playmaker_app)
