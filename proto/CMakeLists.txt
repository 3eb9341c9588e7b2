# proto: the wire format shared by sim_side and compositor. Depends on the C++ standard library only.
helio_library_sources(HELIO_PROTO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_proto STATIC ${HELIO_PROTO_SOURCES})
target_include_directories(helio_proto PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
helio_unit_tests(proto_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_proto)

# Seed corpus writer for the fuzzer (see proto/fuzz/make_corpus.cpp).
if(HELIO_BUILD_TESTS)
  add_executable(proto_make_corpus fuzz/make_corpus.cpp)
  target_link_libraries(proto_make_corpus PRIVATE helio_proto)
endif()

# libFuzzer target for the decoder. Off by default; needs clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHELIO_FUZZ=ON
#   cmake --build build-fuzz --target proto_decode_fuzzer
#   build-fuzz/bin/proto_decode_fuzzer -max_total_time=60 <scratch-corpus> proto/fuzz/corpus
option(HELIO_FUZZ "Build the libFuzzer decoder fuzzer (clang only)" OFF)
if(HELIO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HELIO_FUZZ needs clang for libFuzzer; configure with CC=clang CXX=clang++")
  endif()
  set(HELIO_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  # The decoder is rebuilt with coverage and sanitizers; helio_proto stays as it is.
  add_library(helio_proto_fuzzing STATIC ${HELIO_PROTO_SOURCES})
  target_include_directories(helio_proto_fuzzing PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(helio_proto_fuzzing PRIVATE ${HELIO_FUZZ_FLAGS})
  add_executable(proto_decode_fuzzer fuzz/decode_fuzzer.cpp)
  target_compile_options(proto_decode_fuzzer PRIVATE ${HELIO_FUZZ_FLAGS})
  target_link_options(proto_decode_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(proto_decode_fuzzer PRIVATE helio_proto_fuzzing)
endif()
