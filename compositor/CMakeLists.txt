# The compositor library (also used by the embedded mode) and the helio-compositor daemon.
# Depends on proto only, never on sim_side.
helio_library_sources(HELIO_COMPOSITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
# helio_tap_main.cpp is the second executable's main, not library code.
list(FILTER HELIO_COMPOSITOR_SOURCES EXCLUDE REGEX "/helio_tap_main\\.cpp$")
add_library(helio_compositor STATIC ${HELIO_COMPOSITOR_SOURCES})
target_include_directories(helio_compositor PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/heliograph>)
target_link_libraries(helio_compositor
  PUBLIC helio_proto MPI::MPI_CXX cppzmq Threads::Threads
  PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype)
helio_embed(helio_compositor helio_font_dejavu_sans ${HELIO_FONT_FILE})

add_executable(helio-compositor main.cpp)
target_link_libraries(helio-compositor PRIVATE helio_compositor)
# helio-tap: subscribes to a compositor's live tap, prints each frame, keeps the latest PNGs.
add_executable(helio-tap helio_tap_main.cpp)
target_link_libraries(helio-tap PRIVATE helio_compositor)
helio_unit_tests(compositor_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_compositor PNG::PNG ZLIB::ZLIB)
