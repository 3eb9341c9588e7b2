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
option(HELIO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HELIO_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(OpenCL 1.2 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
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
add_subdirectory(cmd)
add_subdirectory(examples)
if(HELIO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

# Installation: headers keep their folder (#include "sim_side/renderer.hpp"), libraries and
# programs go to the usual places, and a CMake package lets a simulation code say
# find_package(heliograph) and link heliograph::heliograph.
include(CMakePackageConfigHelpers)
set(HELIO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/heliograph)
# (tap/ is helio-tap's alone and in no installed library.)
foreach(dir proto io sim_side compositor kernels embedded)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heliograph/${dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" PATTERN "*_test*" EXCLUDE PATTERN "fuzz" EXCLUDE)
endforeach()
install(DIRECTORY kernels/ DESTINATION ${CMAKE_INSTALL_DATADIR}/heliograph/kernels FILES_MATCHING PATTERN "*.cl")
install(TARGETS heliograph helio_proto helio_io helio_kernels helio_compositor helio_embedded EXPORT heliographTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/heliograph)
install(TARGETS helio-compositor helio-config helio-colormaps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT heliographTargets NAMESPACE heliograph:: DESTINATION ${HELIO_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/heliographConfig.cmake.in ${CMAKE_BINARY_DIR}/heliographConfig.cmake
                              INSTALL_DESTINATION ${HELIO_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/heliographConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/heliographConfig.cmake ${CMAKE_BINARY_DIR}/heliographConfigVersion.cmake
        DESTINATION ${HELIO_INSTALL_CMAKEDIR})
install(FILES README.md NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
