# helio-demo: an MPI mini-simulation that feeds heliograph analytic, time-evolving fields (or a
# replayed .npy array) through the same Renderer calls a real code makes. Its pieces live in the
# library helio_demo_core so that the unit tests (examples/*_test.cpp -> demo_tests) and the MPI
# test (tests/mpi/demo_mpi.cpp) drive exactly the code the executable runs.
helio_library_sources(HELIO_DEMO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
list(FILTER HELIO_DEMO_SOURCES EXCLUDE REGEX "/helio_demo\\.cpp$")
add_library(helio_demo_core STATIC ${HELIO_DEMO_SOURCES})
target_include_directories(helio_demo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(helio_demo_core PUBLIC heliograph MPI::MPI_CXX PRIVATE toml11::toml11)

add_executable(helio-demo ${CMAKE_CURRENT_SOURCE_DIR}/helio_demo.cpp)
target_link_libraries(helio-demo PRIVATE helio_demo_core heliograph MPI::MPI_CXX)

helio_unit_tests(demo_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_demo_core)

if(HELIO_BUILD_TESTS)
  # Every example configuration must load cleanly, both for the renderer (helio-config) and
  # for the demo's own [demo] table (helio-demo --check).
  file(GLOB HELIO_EXAMPLE_TOMLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
  foreach(toml ${HELIO_EXAMPLE_TOMLS})
    get_filename_component(name ${toml} NAME_WE)
    add_test(NAME example_config_${name} COMMAND $<TARGET_FILE:helio-config> check ${toml})
    add_test(NAME example_demo_check_${name} COMMAND $<TARGET_FILE:helio-demo> --check ${toml})
    set_tests_properties(example_config_${name} example_demo_check_${name} PROPERTIES
      FAIL_REGULAR_EXPRESSION "error:"
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
  if(TARGET demo_tests)
    add_dependencies(demo_tests helio-demo helio-config)
  endif()
endif()
