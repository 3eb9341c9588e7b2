# Cross-library tests: CPU reference renderers, seamlessness across subdomains, MPI end-to-end runs.
file(GLOB HELIO_CROSS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB HELIO_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render_harness.cpp)
if(HELIO_CROSS_TESTS)
  add_executable(cross_tests ${HELIO_CROSS_TESTS} ${HELIO_REFERENCE_SOURCES})
  target_include_directories(cross_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(cross_tests PRIVATE helio_sim_side helio_compositor GTest::gtest GTest::gtest_main)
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
  target_link_libraries(${name} PRIVATE helio_sim_side helio_compositor GTest::gtest)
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

# find_package(heliograph) from an installed tree, in an outside project.
add_test(NAME install_and_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${HELIO_FORTRAN})
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 300 PROCESSORS 2)

# docs/CONFIG.md is generated from the key table; it must not drift from the code.
add_test(NAME docs_config_matches_code COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gen_config_doc.sh --check)
set_tests_properties(docs_config_matches_code PROPERTIES ENVIRONMENT "HELIO_BIN=${CMAKE_BINARY_DIR}/bin")

# Daemon end-to-end: the test plays the simulation ranks and starts `mpiexec -n 2
# helio-compositor` and helio-tap itself, so ctest runs it directly (not under mpiexec).
add_executable(compositor_e2e ${CMAKE_CURRENT_SOURCE_DIR}/daemon/compositor_e2e.cpp)
target_include_directories(compositor_e2e PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(compositor_e2e PRIVATE helio_compositor PNG::PNG GTest::gtest GTest::gtest_main)
target_compile_definitions(compositor_e2e PRIVATE
  HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}"
  MPIEXEC_EXE="${MPIEXEC_EXECUTABLE}"
  HELIO_COMPOSITOR_EXE="$<TARGET_FILE:helio-compositor>" HELIO_TAP_EXE="$<TARGET_FILE:helio-tap>"
  FLOOD_SENDER_EXE="$<TARGET_FILE:flood_sender>")
add_dependencies(compositor_e2e helio-compositor helio-tap flood_sender)
# The flood test's hostile sender, a process of its own.
add_executable(flood_sender ${CMAKE_CURRENT_SOURCE_DIR}/daemon/flood_sender.cpp)
target_include_directories(flood_sender PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(flood_sender PRIVATE helio_compositor)
gtest_discover_tests(compositor_e2e DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180 PROCESSORS 2
  ENVIRONMENT "HELIO_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Faults against the real daemon: a full disk, a removed or read-only output folder, the group
# killed with SIGKILL and restarted under streaming simulation ranks (fault_sim), a simulation
# rank killed mid-run. Mounting a tmpfs needs root; without it the test takes the unprivileged
# path it names in its output.
add_executable(fault_sim ${CMAKE_CURRENT_SOURCE_DIR}/daemon/fault_sim.cpp)
target_include_directories(fault_sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fault_sim PRIVATE helio_sim_side MPI::MPI_CXX)
add_executable(faults_e2e ${CMAKE_CURRENT_SOURCE_DIR}/daemon/faults_e2e.cpp)
target_include_directories(faults_e2e PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(faults_e2e PRIVATE helio_compositor PNG::PNG GTest::gtest GTest::gtest_main)
target_compile_definitions(faults_e2e PRIVATE
  HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}"
  MPIEXEC_EXE="${MPIEXEC_EXECUTABLE}" FAULT_SIM_EXE="$<TARGET_FILE:fault_sim>"
  HELIO_COMPOSITOR_EXE="$<TARGET_FILE:helio-compositor>" HELIO_TAP_EXE="$<TARGET_FILE:helio-tap>")
add_dependencies(faults_e2e helio-compositor helio-tap fault_sim)
gtest_discover_tests(faults_e2e DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 240 PROCESSORS 2
  ENVIRONMENT "HELIO_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# scripts/render.py as a user runs it, on Debian's python3 (standard library only): movies from
# generated frames, checked with ffprobe, and the preview through helio-preview. ffmpeg is one of
# the dependencies (scripts/deps.sh); without it the test fails saying so.
find_program(HELIO_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HELIO_SYSTEM_PYTHON3)
  set(HELIO_SYSTEM_PYTHON3 /usr/bin/python3)
endif()
if(TARGET cross_tests)
  add_dependencies(cross_tests helio-preview)
endif()
add_test(NAME render_py COMMAND ${HELIO_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/render_py_test.py)
set_tests_properties(render_py PROPERTIES TIMEOUT 180
  ENVIRONMENT "HELIO_BIN=$<TARGET_FILE_DIR:helio-preview>")
add_test(NAME docs_gallery_matches_examples COMMAND ${HELIO_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gallery_test.py)

# The whole pipeline with real processes: 4 simulation ranks, a 2-rank compositor group, the
# tap, then the embedded mode (tests/pipeline_e2e.sh drives it).
add_executable(pipeline_driver ${CMAKE_CURRENT_SOURCE_DIR}/mpi/pipeline_driver.cpp ${HELIO_REFERENCE_SOURCES})
target_include_directories(pipeline_driver PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pipeline_driver PRIVATE helio_embedded helio_sim_side helio_compositor GTest::gtest)
target_compile_definitions(pipeline_driver PRIVATE
  HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(pipeline_driver helio-compositor helio-tap)
add_test(NAME pipeline_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_e2e.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(pipeline_e2e PROPERTIES TIMEOUT 300 PROCESSORS 2)
# 8 simulation ranks and a 2-rank group on 2 cores: every frame complete, as in the embedded mode.
add_test(NAME skew_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/skew_e2e.sh ${CMAKE_BINARY_DIR}/bin 3
         $<TARGET_FILE:flood_sender>)
set_tests_properties(skew_e2e PROPERTIES TIMEOUT 300 PROCESSORS 2)

# Two hosts (#17): simulation ranks and a compositor group in two network namespaces joined by
# a veth pair, CURVE on, then a bandwidth cap and a 5 s partition (tests/two_hosts_e2e.sh).
# Where namespaces cannot be made (no root) it says so and is skipped (exit 77).
add_test(NAME two_hosts_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts_e2e.sh ${CMAKE_BINARY_DIR}/bin
         $<TARGET_FILE:fault_sim>)
set_tests_properties(two_hosts_e2e PROPERTIES TIMEOUT 240 PROCESSORS 2 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Soak: 8 simulation ranks render many small frames into a 2-rank compositor group while
# resident memory and descriptors are watched on both sides (tests/soak_e2e.sh drives it; the
# bench suite bench/suite_soak.sh runs it for 2000 frames).
add_executable(soak_driver ${CMAKE_CURRENT_SOURCE_DIR}/mpi/soak_driver.cpp)
target_include_directories(soak_driver PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(soak_driver PRIVATE helio_sim_side)
add_dependencies(soak_driver helio-compositor)
add_test(NAME soak_short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_e2e.sh ${CMAKE_BINARY_DIR}/bin 200)
set_tests_properties(soak_short PROPERTIES TIMEOUT 120 PROCESSORS 2)

# helio-tap's live page in headless Chromium (installed by the script when missing): a small
# demo through a compositor and the tap; screenshots in <build>/test-artifacts/live_page/.
add_test(NAME live_page_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_page_e2e.sh ${CMAKE_BINARY_DIR}/bin
                                         ${CMAKE_BINARY_DIR}/test-artifacts/live_page)
set_tests_properties(live_page_e2e PROPERTIES TIMEOUT 300 PROCESSORS 2)

# The demo's MPI test drives helio-demo's core loop (examples/demo_run.hpp).
if(TARGET demo_mpi AND TARGET helio_demo_core)
  target_link_libraries(demo_mpi PRIVATE helio_demo_core)
endif()

# The C and Fortran API (api/): what libheliograph.so exports, and a host with toml11 symbols of
# its own linking it safely (api/symbols_test.sh); the C and Fortran examples drawing
# helio-demo's frames, embedded and through helio-compositor (api/api_examples_test.sh).
add_executable(png_diff ${CMAKE_CURRENT_SOURCE_DIR}/api/png_diff.cpp)
target_include_directories(png_diff PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(png_diff PRIVATE helio_compositor)
add_executable(host_conflict_shared ${CMAKE_CURRENT_SOURCE_DIR}/api/host_conflict.cpp)
target_include_directories(host_conflict_shared PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(host_conflict_shared PRIVATE heliograph)
add_executable(host_conflict_static ${CMAKE_CURRENT_SOURCE_DIR}/api/host_conflict.cpp)
target_include_directories(host_conflict_static PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(host_conflict_static PRIVATE helio_sim_side)
add_test(NAME api_symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/api/symbols_test.sh $<TARGET_FILE:heliograph>
         $<TARGET_FILE:host_conflict_shared> $<TARGET_FILE:host_conflict_static>)
set(HELIO_API_EXAMPLES islands_c)
if(HELIO_FORTRAN)
  list(APPEND HELIO_API_EXAMPLES islands_fortran)
endif()
string(REPLACE ";" " " HELIO_API_EXAMPLES "${HELIO_API_EXAMPLES}")
add_test(NAME api_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/api/api_examples_test.sh ${CMAKE_BINARY_DIR}/bin
         ${PROJECT_SOURCE_DIR} "${HELIO_API_EXAMPLES}")
set_tests_properties(api_examples PROPERTIES TIMEOUT 400 PROCESSORS 2)
