file(GLOB TUMBLE_KIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TARGET tumble_kit)
    tumble_add_gtest(tumble_kit_tests SOURCES ${TUMBLE_KIT_TEST_SOURCES} LIBS Tumble::kit)
endif()
