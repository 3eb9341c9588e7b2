# proto: the wire format shared by sim_side and compositor. Depends on the C++ standard library only.
helio_library_sources(HELIO_PROTO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_proto STATIC ${HELIO_PROTO_SOURCES})
target_include_directories(helio_proto PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
helio_unit_tests(proto_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_proto)
