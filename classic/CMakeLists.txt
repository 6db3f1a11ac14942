# Part I of the book: physics by hand (vectors, reflection, time of impact, Euler and Verlet, relaxation),
# and the models of the Pool End Game and the Ball and Spring Toy.
file(GLOB_RECURSE TUMBLE_CLASSIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE TUMBLE_CLASSIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tumble/*.h)

if(NOT TUMBLE_CLASSIC_SOURCES)
    return()
endif()
add_library(tumble_classic ${TUMBLE_CLASSIC_SOURCES} ${TUMBLE_CLASSIC_HEADERS})
add_library(Tumble::classic ALIAS tumble_classic)
set_target_properties(tumble_classic PROPERTIES OUTPUT_NAME tumble_classic EXPORT_NAME classic)
target_include_directories(tumble_classic
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tumble_classic PUBLIC tumble_engine PRIVATE $<BUILD_INTERFACE:tumble_strict_warnings>)

install(TARGETS tumble_classic EXPORT TumbleTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tumble DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
