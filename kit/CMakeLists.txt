# The game kit: window, input, fixed-tick frame loop, Render World, code-drawn art, text, synthesised sound,
# timer, settings reader and the headless runner shared by every game (docs/kit.md).
find_package(SDL2 QUIET CONFIG)
find_package(PkgConfig REQUIRED)
if(NOT TARGET SDL2::SDL2)
    pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
    add_library(SDL2::SDL2 ALIAS PkgConfig::SDL2)
endif()
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_path(TUMBLE_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

file(GLOB TUMBLE_KIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB TUMBLE_KIT_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tumble/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/include/tumble/kit/*.h)

add_library(tumble_kit STATIC ${TUMBLE_KIT_SOURCES} ${TUMBLE_KIT_HEADERS})
add_library(Tumble::kit ALIAS tumble_kit)
target_include_directories(tumble_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${TUMBLE_STB_INCLUDE_DIR})
target_compile_features(tumble_kit PUBLIC cxx_std_20)
# SDL and tinyxml2 stay private: game code (the Object World) never sees them.
# The kit uses the engine's header-only math (Vec2) but none of its code, so it does not link the engine.
target_include_directories(tumble_kit PUBLIC $<TARGET_PROPERTY:tumble_engine,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(tumble_kit PRIVATE SDL2::SDL2 PkgConfig::TINYXML2 tumble_warnings)
target_compile_definitions(tumble_kit PRIVATE
    TUMBLE_KIT_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    TUMBLE_KIT_BOLD_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf")
# Painting the sprites is millions of pixel shader calls: optimise those files in debug builds too, so that
# debug and sanitizer runs of the screenshot tests stay fast (they are still instrumented).
set_source_files_properties(src/canvas.cpp src/art_pool.cpp src/art_toy.cpp src/art_misc.cpp src/art_cannon.cpp
    src/synth.cpp
    PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")
