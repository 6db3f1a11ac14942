tumble_add_game(tumble OBJECTS catalogue.cpp launcher.cpp launcher_render.cpp MAIN main.cpp)
