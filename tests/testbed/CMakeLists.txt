# The testbed: every sample headless (no NaN, nothing lost, a picture), determinism, the mouse drag, pause and single
# step, the draw toggles, the command line and golden screenshots.
file(GLOB TUMBLE_TESTBED_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TARGET tumble_testbed)
    tumble_add_gtest(tumble_testbed_tests SOURCES ${TUMBLE_TESTBED_TEST_SOURCES} LIBS tumble_testbed)
    target_compile_definitions(tumble_testbed_tests PRIVATE TUMBLE_TESTBED_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
endif()
