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
  add_dependencies(cross_tests helio-colormaps)
  gtest_discover_tests(cross_tests DISCOVERY_TIMEOUT 60)
endif()

# MPI tests: each tests/mpi/<name>.cpp is a GoogleTest program with its own MPI main, run by
# ctest under mpiexec with 2 and 4 ranks (oversubscribed: the CI machine has 2 cores).
file(GLOB HELIO_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*_mpi.cpp)
foreach(src ${HELIO_MPI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_main.cpp ${HELIO_REFERENCE_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE heliograph helio_compositor GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}")
  foreach(n 2 4)
    add_test(NAME ${name}_np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}_np${n} PROPERTIES TIMEOUT 300 PROCESSORS 2
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endforeach()

# The demo's MPI test drives helio-demo's core loop (examples/demo_run.hpp).
if(TARGET demo_mpi AND TARGET helio_demo_core)
  target_link_libraries(demo_mpi PRIVATE helio_demo_core)
endif()
