# libheliograph.so: what a simulation links, from C++ (helio::Renderer), C (heliograph.h) or
# Fortran (the heliograph module). One shared library built from the simulation side, the
# embedded compositor and the C API, exporting only helio:: and helio_* (exports.map).
helio_library_sources(HELIO_API_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(heliograph SHARED ${HELIO_API_SOURCES}
  $<TARGET_OBJECTS:helio_sim_side> $<TARGET_OBJECTS:helio_embedded> $<TARGET_OBJECTS:helio_compositor>
  $<TARGET_OBJECTS:helio_proto> $<TARGET_OBJECTS:helio_io> $<TARGET_OBJECTS:helio_kernels>)
add_library(heliograph::heliograph ALIAS heliograph)
set_target_properties(heliograph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
helio_include_root(heliograph api)
target_include_directories(heliograph PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# The static libraries give their usage requirements (include roots, OpenCL, ZeroMQ, PNG,
# FreeType, toml11); their objects are already in, so nothing is taken from the archives.
target_link_libraries(heliograph
  # Open MPI's mpi.h brings its C++ bindings into C++ code, so C++ consumers link those too.
  PUBLIC MPI::MPI_C $<$<LINK_LANGUAGE:CXX>:MPI::MPI_CXX>
  PRIVATE helio_embedded helio_sim_side helio_compositor helio_proto helio_io helio_kernels)
target_link_options(heliograph PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--no-undefined)
helio_unit_tests(api_tests ${CMAKE_CURRENT_SOURCE_DIR} heliograph)

# The Fortran module: wrappers over the C API, in a library of its own so that C and C++
# users of libheliograph need no Fortran runtime.
if(HELIO_FORTRAN)
  add_library(heliograph_fortran SHARED heliograph.f90)
  add_library(heliograph::heliograph_fortran ALIAS heliograph_fortran)
  set_target_properties(heliograph_fortran PROPERTIES Fortran_MODULE_DIRECTORY ${HELIO_FORTRAN_MODULES}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    # Installed, it finds libheliograph.so beside itself: a program's own rpath (DT_RUNPATH)
    # does not reach the libraries its libraries need.
    INSTALL_RPATH "$ORIGIN")
  target_include_directories(heliograph_fortran PUBLIC $<BUILD_INTERFACE:${HELIO_FORTRAN_MODULES}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/heliograph>)
  target_link_libraries(heliograph_fortran PUBLIC heliograph)
endif()
