# Each library folder keeps one concept per .hpp/.cpp pair and its tests beside it as
# <concept>_test.cpp. These helpers pick the two sets apart so folders need no file lists
# that drift from what is on disk.

# helio_library_sources(<out_var> <dir>): the non-test .cpp files of <dir> and its subfolders
# (a library's folders sort its concepts; fuzz/ holds libFuzzer entry points, not library code).
function(helio_library_sources out dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "_test\\.cpp$")
  list(FILTER srcs EXCLUDE REGEX "/main\\.cpp$")
  list(FILTER srcs EXCLUDE REGEX "/fuzz/")
  set(${out} ${srcs} PARENT_SCOPE)
endfunction()

# helio_unit_tests(<name> <dir> <libs...>): one GoogleTest executable from the *_test.cpp files
# of <dir> and its subfolders.
function(helio_unit_tests name dir)
  if(NOT HELIO_BUILD_TESTS)
    return()
  endif()
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT tests)
    return()
  endif()
  add_executable(${name} ${tests})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  # Test helpers shared by every folder (tests/support/) are included from the repository
  # root; only test targets get it here, not through a library.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HELIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELIO_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "HELIO_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp")
endfunction()

# helio_include_root(<target> <folder>...): the build-tree include root of <target> holds only
# the named top-level folders (links into the source tree), so that a library's sources can
# include its own folder and what it links (whose roots come with the link) and nothing else:
# sim_side/ including compositor/ does not compile. Installed, every header sits under one
# include/heliograph/ root, as before.
function(helio_include_root target)
  set(root ${CMAKE_BINARY_DIR}/include-roots/${target})
  file(MAKE_DIRECTORY ${root})
  foreach(folder ${ARGN})
    if(NOT EXISTS ${root}/${folder})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/heliograph>)
endfunction()
