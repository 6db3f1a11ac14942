file(GLOB TUMBLE_GAMES_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TARGET tumble_game_pool AND TARGET tumble_game_ballspring AND TARGET tumble_game_tumble)
    tumble_add_gtest(tumble_games_tests SOURCES ${TUMBLE_GAMES_TEST_SOURCES}
        LIBS tumble_game_pool tumble_game_ballspring tumble_game_tumble)
    # The launcher test starts the real programs from bin/.
    add_dependencies(tumble_games_tests pool ballspring tumble)
    target_compile_definitions(tumble_games_tests PRIVATE
        TUMBLE_GAMES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/games"
        TUMBLE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
endif()
# The Part II programs (getting_started_test.cpp, cannon_test.cpp, cannon_stars_test.cpp, manifold_experiment_test.cpp).
foreach(lib tumble_game_getting_started tumble_game_cannon tumble_game_cannon_stars tumble_game_manifold_experiment)
    if(TARGET tumble_games_tests AND TARGET ${lib})
        target_link_libraries(tumble_games_tests PRIVATE ${lib})
    endif()
endforeach()
