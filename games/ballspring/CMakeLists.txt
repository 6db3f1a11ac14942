tumble_add_game(ballspring OBJECTS toy_game.cpp toy_render.cpp MAIN main.cpp LIBS Tumble::classic)
