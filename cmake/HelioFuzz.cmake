# libFuzzer targets (option HELIO_FUZZ, clang only). Each fuzzer is built from its own copy of
# the code it exercises, compiled with coverage and ASan + UBSan; the normal libraries stay as
# they are. bench/fuzz.sh configures a build-fuzz folder with this on and runs them all:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHELIO_FUZZ=ON -DHELIO_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target proto_decode_fuzzer config_fuzzer npy_fuzzer
option(HELIO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(HELIO_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HELIO_FUZZ needs clang for libFuzzer; configure with CC=clang CXX=clang++")
endif()
set(HELIO_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)

# helio_fuzzer(<name> <entry.cpp> [SOURCES <instrumented sources...>] [LIBS <libraries...>])
function(helio_fuzzer name entry)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${entry} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HELIO_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
endfunction()
