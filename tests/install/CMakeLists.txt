# Installs the build into a scratch prefix and builds a tiny outside project against it, once with
# find_package(Tumble) and once with pkg-config, so the installed package cannot rot.
set(TUMBLE_INSTALL_TEST_FLAGS "")
if(TUMBLE_SANITIZE)
    set(TUMBLE_INSTALL_TEST_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install.package_is_usable_from_an_outside_project
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
        -DCXX=${CMAKE_CXX_COMPILER}
        -DEXTRA_FLAGS=${TUMBLE_INSTALL_TEST_FLAGS}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.package_is_usable_from_an_outside_project PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
