# Each library folder keeps one concept per .hpp/.cpp pair and its tests beside it as
# <concept>_test.cpp. These helpers pick the two sets apart so folders need no file lists
# that drift from what is on disk.

# helio_library_sources(<out_var> <dir>...): the non-test .cpp files of each <dir> (a library
# may keep a concept's files in a subfolder, e.g. compositor/strategies/).
function(helio_library_sources out)
  set(srcs)
  foreach(dir ${ARGN})
    file(GLOB dir_srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    list(APPEND srcs ${dir_srcs})
  endforeach()
  list(FILTER srcs EXCLUDE REGEX "_test\\.cpp$")
  list(FILTER srcs EXCLUDE REGEX "/main\\.cpp$")
  set(${out} ${srcs} PARENT_SCOPE)
endfunction()

# helio_unit_tests(<name> <dirs> <libs...>): one GoogleTest executable from <dir>/*_test.cpp of
# each folder in <dirs> (one folder, or a quoted list "a;a/sub").
function(helio_unit_tests name dirs)
  if(NOT HELIO_BUILD_TESTS)
    return()
  endif()
  set(tests)
  foreach(dir ${dirs})
    file(GLOB dir_tests CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    list(APPEND tests ${dir_tests})
  endforeach()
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
