# Cross-library tests: CPU reference renderers, seamlessness across subdomains, MPI end-to-end runs.
file(GLOB HELIO_CROSS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB HELIO_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render_harness.cpp)
if(HELIO_CROSS_TESTS)
  add_executable(cross_tests ${HELIO_CROSS_TESTS} ${HELIO_REFERENCE_SOURCES})
  target_include_directories(cross_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(cross_tests PRIVATE heliograph helio_compositor GTest::gtest GTest::gtest_main)
  target_compile_definitions(cross_tests PRIVATE
    HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(cross_tests DISCOVERY_TIMEOUT 60)
endif()
