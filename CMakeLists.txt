cmake_minimum_required(VERSION 3.25)
project(heliograph VERSION 0.1.0 LANGUAGES C CXX)

# In-situ renderer for MPI plasma simulations. The folder layout follows
# ../shared/design/ARCHITECTURE.md: proto <- sim_side, proto <- compositor, proto <- tap, never sideways.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Rebuilds of several work trees share object files when ccache is there (optional).
find_program(HELIO_CCACHE ccache)
if(HELIO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${HELIO_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HELIO_CCACHE})
endif()

option(HELIO_BUILD_TESTS "Build the GoogleTest suites" ON)
# The heliograph Fortran module (api/heliograph.f90) and the Fortran example need gfortran.
option(HELIO_FORTRAN "Build the Fortran module and its example" ON)
if(HELIO_FORTRAN)
  enable_language(Fortran)
  set(HELIO_FORTRAN_MODULES ${CMAKE_BINARY_DIR}/fortran-modules)  # heliograph.mod, built and installed
endif()
option(HELIO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HELIO_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(OpenCL 1.2 REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
if(HELIO_FORTRAN)
  find_package(MPI REQUIRED COMPONENTS Fortran)
endif()
find_package(cppzmq REQUIRED)
find_package(PNG REQUIRED)
find_package(toml11 REQUIRED)
find_package(Freetype REQUIRED)
# cpp-httplib for helio-tap's web page; Debian ships it as a shared library with a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(HELIO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# DejaVu Sans is embedded so that labels never depend on fonts present at run time.
set(HELIO_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font embedded for overlay text (fonts-dejavu-core)")
if(NOT EXISTS "${HELIO_FONT_FILE}")
  message(FATAL_ERROR "Font ${HELIO_FONT_FILE} not found: install fonts-dejavu-core "
                      "or set -DHELIO_FONT_FILE=/path/to/DejaVuSans.ttf")
endif()

include(GNUInstallDirs)
include(cmake/HelioEmbed.cmake)
include(cmake/HelioTargets.cmake)
include(cmake/HelioFuzz.cmake)

add_subdirectory(proto)
add_subdirectory(io)
add_subdirectory(kernels)
add_subdirectory(sim_side)
add_subdirectory(compositor)
add_subdirectory(tap)
add_subdirectory(embedded)
add_subdirectory(api)
add_subdirectory(cmd)
add_subdirectory(examples)
if(HELIO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

# Installation: libheliograph.so (and the Fortran module's library), the headers of the public
# API only (keeping their folders: #include "sim_side/renderer.hpp"; the C header beside them),
# every program the documentation has users run, and a CMake package and pkg-config files so
# that a simulation says find_package(heliograph) or pkg-config heliograph.
include(CMakePackageConfigHelpers)
set(HELIO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/heliograph)
set(HELIO_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/heliograph)
# renderer.hpp and embedded_compositor.hpp with what they include (tests/install_test.sh
# compiles a consumer against exactly this set).
set(HELIO_PUBLIC_HEADERS
  sim_side/renderer.hpp sim_side/field/block.hpp sim_side/field/field_source.hpp
  sim_side/config/config.hpp sim_side/config/field_request.hpp sim_side/transport/message_sink.hpp
  proto/answer.hpp proto/messages.hpp proto/display_list.hpp proto/tile.hpp
  embedded/embedded_compositor.hpp)
foreach(h ${HELIO_PUBLIC_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES ${h} DESTINATION ${HELIO_INSTALL_INCLUDEDIR}/${dir})
endforeach()
install(FILES include/heliograph.h DESTINATION ${HELIO_INSTALL_INCLUDEDIR})
install(TARGETS heliograph EXPORT heliographTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${HELIO_INSTALL_INCLUDEDIR})
if(HELIO_FORTRAN)
  install(TARGETS heliograph_fortran EXPORT heliographTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # The .mod file is gfortran's; other compilers build api/heliograph.f90 (installed beside it).
  install(FILES ${HELIO_FORTRAN_MODULES}/heliograph.mod api/heliograph.f90 DESTINATION ${HELIO_INSTALL_INCLUDEDIR})
endif()
install(TARGETS helio-compositor helio-tap helio-preview helio-config helio-colormaps helio-demo
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/render.py DESTINATION ${CMAKE_INSTALL_BINDIR})
file(RELATIVE_PATH HELIO_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
foreach(pc heliograph heliograph-fortran)
  if(pc STREQUAL "heliograph-fortran" AND NOT HELIO_FORTRAN)
    continue()
  endif()
  configure_file(cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
install(EXPORT heliographTargets NAMESPACE heliograph:: DESTINATION ${HELIO_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/heliographConfig.cmake.in ${CMAKE_BINARY_DIR}/heliographConfig.cmake
                              INSTALL_DESTINATION ${HELIO_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/heliographConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/heliographConfig.cmake ${CMAKE_BINARY_DIR}/heliographConfigVersion.cmake
        DESTINATION ${HELIO_INSTALL_CMAKEDIR})
install(FILES README.md NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
