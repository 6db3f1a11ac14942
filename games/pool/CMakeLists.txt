tumble_add_game(pool OBJECTS pool_game.cpp pool_render.cpp MAIN main.cpp LIBS Tumble::classic)
