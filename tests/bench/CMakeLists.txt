# Smoke test of the side-by-side benchmark's scenes: each builds and steps a few times in each engine.
if(TARGET tumble_bench_compare_engines)
    file(GLOB TUMBLE_BENCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    tumble_add_gtest(tumble_bench_tests SOURCES ${TUMBLE_BENCH_TESTS} LIBS tumble_bench_compare_engines)
elseif(TARGET tumble_bench_scenes)
    file(GLOB TUMBLE_BENCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tumble_scenes_test.cpp)
    tumble_add_gtest(tumble_bench_tests SOURCES ${TUMBLE_BENCH_TESTS} LIBS tumble_bench_scenes)
endif()
