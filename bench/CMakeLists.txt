# Benchmarks print figures; they are built but never run by ctest.
file(GLOB HELIO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${HELIO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "_" "-" exe ${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE helio_sim_side helio_compositor)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})  # benchmarks may use anything
endforeach()
# bench-compositor starts the daemon under mpiexec.
if(TARGET bench-compositor)
  target_compile_definitions(bench-compositor PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(bench-compositor helio-compositor)
endif()

# bench-peers: heliograph's side of the comparison with VTK and yt (bench/suite_peers.sh),
# judged by the double-precision reference renderer of tests/reference/.
add_executable(bench-peers peers/bench_peers.cpp peers/peer_scene.cpp peers/npy_file.cpp
  ${PROJECT_SOURCE_DIR}/tests/reference/volume_reference.cpp ${PROJECT_SOURCE_DIR}/tests/reference/march_reference.cpp)
target_link_libraries(bench-peers PRIVATE helio_sim_side helio_compositor)
target_include_directories(bench-peers PRIVATE ${PROJECT_SOURCE_DIR})

# bench-accuracy: several files, and the volume reference renderer from tests/reference.
file(GLOB HELIO_BENCH_ACCURACY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_accuracy/*.cpp)
add_executable(bench-accuracy ${HELIO_BENCH_ACCURACY_SOURCES} ${PROJECT_SOURCE_DIR}/tests/reference/volume_reference.cpp
  ${PROJECT_SOURCE_DIR}/tests/reference/march_reference.cpp)
target_include_directories(bench-accuracy PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-accuracy PRIVATE helio_sim_side helio_compositor)

# bench-throughput: the renderers against plain OpenMP loops; only the loops' file is built
# for this machine's own instruction set, so the library code stays as shipped.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  add_executable(bench-throughput throughput/main.cpp throughput/plain_loops.cpp throughput/naive_opencl.cpp)
  target_link_libraries(bench-throughput PRIVATE helio_sim_side helio_compositor OpenMP::OpenMP_CXX)
  target_include_directories(bench-throughput PRIVATE ${PROJECT_SOURCE_DIR})
  set_source_files_properties(throughput/plain_loops.cpp PROPERTIES COMPILE_OPTIONS "-O3;-march=native")
else()
  message(STATUS "OpenMP not found: bench-throughput is not built")
endif()

# helio-loadgen: N emulated simulation ranks against a compositor group (bench/suite_scale.sh).
file(GLOB HELIO_LOADGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loadgen/*.cpp)
add_executable(helio-loadgen ${HELIO_LOADGEN_SOURCES})
target_link_libraries(helio-loadgen PRIVATE helio_demo_core helio_sim_side helio_compositor)
target_include_directories(helio-loadgen PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(helio-loadgen helio-compositor)
