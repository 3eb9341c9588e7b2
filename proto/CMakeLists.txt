# proto: the wire format shared by sim_side and compositor. Depends on the C++ standard library only.
helio_library_sources(HELIO_PROTO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_proto STATIC ${HELIO_PROTO_SOURCES})
helio_include_root(helio_proto proto)
helio_unit_tests(proto_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_proto)

# Seed corpus writer for the fuzzer (see proto/fuzz/make_corpus.cpp).
if(HELIO_BUILD_TESTS)
  add_executable(proto_make_corpus fuzz/make_corpus.cpp)
  target_link_libraries(proto_make_corpus PRIVATE helio_proto)
endif()

# libFuzzer target for the decoder (cmake/HelioFuzz.cmake). helio_proto_fuzzing is the
# instrumented copy of the wire code, which the other fuzzers link too.
if(HELIO_FUZZ)
  add_library(helio_proto_fuzzing STATIC ${HELIO_PROTO_SOURCES})
  target_include_directories(helio_proto_fuzzing PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(helio_proto_fuzzing PRIVATE ${HELIO_FUZZ_FLAGS})
  helio_fuzzer(proto_decode_fuzzer fuzz/decode_fuzzer.cpp LIBS helio_proto_fuzzing)
endif()
