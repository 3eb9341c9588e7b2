# The compositor library (also used by the embedded mode) and the helio-compositor daemon.
# Depends on proto only, never on sim_side.
# strategies/ holds the compositing strategies (one file each, strategies/strategy.hpp).
set(HELIO_COMPOSITOR_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/strategies)
helio_library_sources(HELIO_COMPOSITOR_SOURCES ${HELIO_COMPOSITOR_DIRS})
# helio_tap_main.cpp is the second executable's main, not library code; the web server and
# its embedded page are helio-tap's alone (helio_tap_web below), so the installed library
# needs no HTTP library.
list(FILTER HELIO_COMPOSITOR_SOURCES EXCLUDE REGEX "/(helio_tap_main|tap_web_server|tap_page)\\.cpp$")
add_library(helio_compositor STATIC ${HELIO_COMPOSITOR_SOURCES})
target_include_directories(helio_compositor PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/heliograph>)
target_link_libraries(helio_compositor
  PUBLIC helio_proto MPI::MPI_CXX cppzmq Threads::Threads
  PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype)
helio_embed(helio_compositor helio_font_dejavu_sans ${HELIO_FONT_FILE})

add_executable(helio-compositor main.cpp)
target_link_libraries(helio-compositor PRIVATE helio_compositor)
# helio-tap's web page: the cpp-httplib server and the page's files, embedded.
add_library(helio_tap_web STATIC tap_web_server.cpp tap_page.cpp)
target_link_libraries(helio_tap_web PUBLIC helio_compositor PRIVATE PkgConfig::HTTPLIB)
helio_embed(helio_tap_web helio_tap_page_html ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.html)
helio_embed(helio_tap_web helio_tap_page_js ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.js)
helio_embed(helio_tap_web helio_tap_page_css ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.css)

# helio-tap: subscribes to a compositor's live tap, prints each frame, keeps the latest PNGs,
# and with --http serves the live page.
add_executable(helio-tap helio_tap_main.cpp)
target_link_libraries(helio-tap PRIVATE helio_tap_web)
helio_unit_tests(compositor_tests "${HELIO_COMPOSITOR_DIRS}" helio_compositor helio_tap_web PkgConfig::HTTPLIB PNG::PNG ZLIB::ZLIB)
