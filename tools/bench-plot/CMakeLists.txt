# bench-plot: bench-compare's scaling CSV as a PNG plot (bench.md "Scaling"). The reading and drawing are a
# library (tests/tools runs them in-process) and a command-line program around it; drawing uses the kit.
if(NOT TARGET tumble_kit)
    return()
endif()
add_library(tumble_tool_bench_plot STATIC scaling_csv.cpp scaling_plot.cpp bench_plot.cpp)
target_include_directories(tumble_tool_bench_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tumble_tool_bench_plot PUBLIC Tumble::kit PRIVATE tumble_warnings)
add_executable(bench-plot main.cpp)
target_link_libraries(bench-plot PRIVATE tumble_tool_bench_plot tumble_warnings)
