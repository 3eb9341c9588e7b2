# The compositor library (also used by the embedded mode); the helio-compositor daemon's main
# is cmd/helio_compositor.cpp. Depends on proto and common only, never on sim_side.
# strategies/ holds the compositing strategies (one file each, strategies/strategy.hpp).
helio_library_sources(HELIO_COMPOSITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_compositor STATIC ${HELIO_COMPOSITOR_SOURCES})
helio_include_root(helio_compositor compositor)
target_link_libraries(helio_compositor
  PUBLIC helio_proto MPI::MPI_CXX cppzmq Threads::Threads
  PRIVATE helio_io PNG::PNG ZLIB::ZLIB Freetype::Freetype)
helio_embed(helio_compositor helio_font_dejavu_sans ${HELIO_FONT_FILE})
helio_unit_tests(compositor_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_compositor helio_io PNG::PNG ZLIB::ZLIB)
