# Tests of the command-line tools in tools/ (bench-plot so far), run in-process through their libraries.
file(GLOB TUMBLE_TOOLS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TARGET tumble_tool_bench_plot)
    tumble_add_gtest(tumble_tools_tests SOURCES ${TUMBLE_TOOLS_TEST_SOURCES} LIBS tumble_tool_bench_plot)
endif()
