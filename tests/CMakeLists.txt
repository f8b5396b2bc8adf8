find_package(GTest REQUIRED)
file(GLOB CAPSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(capsim_tests ${CAPSIM_TEST_SOURCES})
target_link_libraries(capsim_tests PRIVATE capsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(capsim_tests PRIVATE CAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                CAPSIM_BINARY="$<TARGET_FILE:capsim>")
include(GoogleTest)
gtest_discover_tests(capsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
