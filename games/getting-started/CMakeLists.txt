tumble_add_game(getting-started OBJECTS book_world.cpp book_art.cpp gs_objects.cpp gs_game.cpp gs_render.cpp
    MAIN main.cpp LIBS Tumble::engine)
