# Warning sets. Every target is built with warnings as errors; the engine adds -Wshadow and -Wconversion.
add_library(tumble_warnings INTERFACE)
target_compile_options(tumble_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

add_library(tumble_strict_warnings INTERFACE)
target_link_libraries(tumble_strict_warnings INTERFACE tumble_warnings)
target_compile_options(tumble_strict_warnings INTERFACE -Wshadow -Wconversion -Wsign-conversion)
