# helio-demo (its main is cmd/helio_demo.cpp): an MPI mini-simulation that feeds heliograph
# analytic, time-evolving fields (or a replayed .npy array) through the same Renderer calls a
# real code makes. Its pieces live in the library helio_demo_core so that the unit tests
# (examples/*_test.cpp -> demo_tests) and the MPI test (tests/mpi/demo_mpi.cpp) drive exactly
# the code the executable runs.
helio_library_sources(HELIO_DEMO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_demo_core STATIC ${HELIO_DEMO_SOURCES})
helio_include_root(helio_demo_core examples)
target_link_libraries(helio_demo_core PUBLIC helio_sim_side MPI::MPI_CXX PRIVATE toml11::toml11)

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
  # The executable end to end: a short run with no compositor (its frames drop, counted) ends
  # with the summary line; a bad [demo] value stops it with exit 1, naming the key and line.
  set(demo_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  set(demo_run_dir ${CMAKE_BINARY_DIR}/test-tmp/demo-run)
  file(MAKE_DIRECTORY ${demo_run_dir})
  # No endpoint configured: the embedded compositor (linked into helio-demo) takes every frame.
  add_test(NAME demo_run_islands_np2
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:helio-demo>
                   ${CMAKE_CURRENT_SOURCE_DIR}/islands_2d.toml --steps 2
           WORKING_DIRECTORY ${demo_run_dir})
  set_tests_properties(demo_run_islands_np2 PROPERTIES TIMEOUT 120 PROCESSORS 2 ENVIRONMENT "${demo_env}"
    PASS_REGULAR_EXPRESSION "helio-demo: frames=6 render_ms_median=[0-9.]+ blocked_ms_median=[0-9.]+ dropped=0")
  file(WRITE ${CMAKE_BINARY_DIR}/test-data/bad_demo.toml
       "[grid]\nresolution = [16, 16]\nextent = [[0.0, 1.0], [0.0, 1.0]]\n[demo]\nsteps = -1\n")
  add_test(NAME demo_rejects_bad_demo_table
           COMMAND sh -c "\"$0\" \"$1\" 2>&1; echo rc=$?" $<TARGET_FILE:helio-demo> ${CMAKE_BINARY_DIR}/test-data/bad_demo.toml)
  set_tests_properties(demo_rejects_bad_demo_table PROPERTIES ENVIRONMENT "${demo_env}"
    PASS_REGULAR_EXPRESSION "bad_demo.toml:5: error: demo.steps: -1 is out of range .*rc=1")
  if(TARGET demo_tests)
    add_dependencies(demo_tests helio-demo helio-config)
  endif()
endif()

# libFuzzer target for the demo's .npy reader (cmake/HelioFuzz.cmake).
if(HELIO_FUZZ)
  helio_fuzzer(npy_fuzzer fuzz/npy_fuzzer.cpp SOURCES npy_reader.cpp)
endif()

# The C and Fortran examples (examples/api/): a C and a Fortran code linking libheliograph the
# way such codes do, through heliograph.h and the heliograph module. tests/api_examples_test.sh
# runs them embedded and against helio-compositor and compares their frames with helio-demo's.
add_executable(islands_c api/islands.c)
set_target_properties(islands_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(islands_c PRIVATE heliograph m)
if(HELIO_FORTRAN)
  add_executable(islands_fortran api/islands.f90)
  target_link_libraries(islands_fortran PRIVATE heliograph_fortran MPI::MPI_Fortran)
endif()
