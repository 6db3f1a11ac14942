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
