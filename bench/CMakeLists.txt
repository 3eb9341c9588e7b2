# Benchmarks print figures; they are built but never run by ctest.
file(GLOB HELIO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${HELIO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "_" "-" exe ${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE heliograph helio_compositor)
endforeach()
# bench-compositor starts the daemon under mpiexec.
if(TARGET bench-compositor)
  target_compile_definitions(bench-compositor PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(bench-compositor helio-compositor)
endif()
# helio-loadgen: N emulated simulation ranks against a compositor group (bench/suite_scale.sh).
file(GLOB HELIO_LOADGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loadgen/*.cpp)
add_executable(helio-loadgen ${HELIO_LOADGEN_SOURCES})
target_link_libraries(helio-loadgen PRIVATE helio_demo_core heliograph helio_compositor)
add_dependencies(helio-loadgen helio-compositor)
