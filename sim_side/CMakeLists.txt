# libheliograph: everything a simulation rank runs. Depends on proto and kernels, never on compositor.
helio_library_sources(HELIO_SIM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_sim_side STATIC ${HELIO_SIM_SOURCES})
helio_include_root(helio_sim_side sim_side)
target_link_libraries(helio_sim_side
  PUBLIC helio_proto MPI::MPI_CXX
  PRIVATE helio_kernels OpenCL::OpenCL toml11::toml11 cppzmq Threads::Threads)
# The magnitude's square roots vectorize only where sqrt need not set errno (nothing reads it).
set_source_files_properties(field/field_preparation.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
helio_unit_tests(sim_side_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_sim_side toml11::toml11 OpenCL::OpenCL)
# config_test runs the helio-config tool as a user would, so build it with the tests.
if(TARGET sim_side_tests)
  add_dependencies(sim_side_tests helio-config)
endif()

# libFuzzer target for the configuration loader (cmake/HelioFuzz.cmake): the loader's sources,
# instrumented, over any text.
if(HELIO_FUZZ)
  helio_fuzzer(config_fuzzer config/fuzz/config_fuzzer.cpp
    SOURCES config/config.cpp config/config_rules.cpp config/alpha_peaks.cpp config/config_schema.cpp config/config_toml.cpp
            config/cadence.cpp config/field_request.cpp color/colormap.cpp color/colormap_tables.cpp
    LIBS helio_proto_fuzzing toml11::toml11)
endif()
