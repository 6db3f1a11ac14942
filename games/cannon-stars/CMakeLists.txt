# cannon-stars: the Cannon Game (games/cannon) with Chapter 8's contact-listener feedback; a second program on
# the same objects and rules, not a copy.
tumble_add_game(cannon-stars OBJECTS star_feedback.cpp star_art.cpp cannon_stars.cpp
    MAIN main.cpp LIBS tumble_game_cannon)
