# The rigid-body engine: Common, Collision, Dynamics and Joints. No graphics, no I/O, no globals.
file(GLOB_RECURSE TUMBLE_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE TUMBLE_ENGINE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tumble/*.h)

add_library(tumble_engine ${TUMBLE_ENGINE_SOURCES} ${TUMBLE_ENGINE_HEADERS})
add_library(Tumble::engine ALIAS tumble_engine)
set_target_properties(tumble_engine PROPERTIES OUTPUT_NAME tumble EXPORT_NAME engine)
target_compile_features(tumble_engine PUBLIC cxx_std_20)
target_include_directories(tumble_engine
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tumble_engine PRIVATE $<BUILD_INTERFACE:tumble_strict_warnings>)
if(TUMBLE_AVX2)
    # AVX2 without FMA: -mavx2 alone does not allow fused multiply-adds, which would change the bits.
    target_compile_options(tumble_engine PRIVATE -mavx2)
    target_compile_definitions(tumble_engine PRIVATE TUMBLE_USE_AVX2=1)
endif()

install(TARGETS tumble_engine EXPORT TumbleTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tumble DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
