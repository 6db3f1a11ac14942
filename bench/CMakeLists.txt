# Benchmarks. Micro-benchmarks (Google Benchmark) are one program per file in micro/: bench-<file name>.
# Box2D 2.4.1 and Chipmunk are linked into benchmark programs only, never into the engine or the games.
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BOX2D IMPORTED_TARGET box2d)

file(GLOB TUMBLE_MICRO_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
foreach(source ${TUMBLE_MICRO_BENCHES})
    get_filename_component(name ${source} NAME_WE)
    string(REPLACE "_" "-" name ${name})
    add_executable(bench-${name} ${source})
    target_link_libraries(bench-${name} PRIVATE Tumble::engine benchmark::benchmark tumble_warnings)
    if(BOX2D_FOUND)
        target_link_libraries(bench-${name} PRIVATE PkgConfig::BOX2D)
        target_compile_definitions(bench-${name} PRIVATE TUMBLE_BENCH_HAVE_BOX2D=1)
    endif()
endforeach()

# The side-by-side benchmark (spec/bench.md). The scenes are written once: engine-neutral recipes and their Tumble
# builder in scenes/ (a library the tests and a testbed can link), the Box2D 2.4.1 and Chipmunk 7 builders in
# compare/ (linked into benchmark programs and their smoke test only).
add_library(tumble_bench_scenes STATIC scenes/scene.cpp scenes/runner.cpp scenes/tumble_scenes.cpp)
target_include_directories(tumble_bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
target_link_libraries(tumble_bench_scenes PUBLIC Tumble::engine PRIVATE tumble_warnings)

find_library(CHIPMUNK_LIBRARY chipmunk)
find_path(CHIPMUNK_INCLUDE_DIR chipmunk/chipmunk.h)
if(BOX2D_FOUND AND CHIPMUNK_LIBRARY AND CHIPMUNK_INCLUDE_DIR)
    add_library(tumble_bench_compare_engines STATIC compare/box2d_scene.cpp compare/chipmunk_scene.cpp)
    target_include_directories(tumble_bench_compare_engines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/compare)
    target_include_directories(tumble_bench_compare_engines SYSTEM PRIVATE ${CHIPMUNK_INCLUDE_DIR})
    target_link_libraries(tumble_bench_compare_engines PUBLIC tumble_bench_scenes PkgConfig::BOX2D
                          ${CHIPMUNK_LIBRARY} PRIVATE tumble_warnings)
    add_executable(bench-compare compare/main.cpp)
    target_link_libraries(bench-compare PRIVATE tumble_bench_compare_engines tumble_warnings)
else()
    message(STATUS "bench-compare needs Box2D 2.4.1 (libbox2d-dev) and Chipmunk 7 (libchipmunk-dev): not built")
endif()
