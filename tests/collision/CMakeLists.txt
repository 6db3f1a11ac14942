file(GLOB TUMBLE_COLLISION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tumble_add_gtest(tumble_collision_tests SOURCES ${TUMBLE_COLLISION_TEST_SOURCES} LIBS Tumble::engine)
# polygon_world_manifold_test.cpp checks the narrow phase's internal polygon manifold (engine/src/collision).
target_include_directories(tumble_collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
