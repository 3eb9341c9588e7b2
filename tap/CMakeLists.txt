# helio-tap's library: what the tap client keeps of the frames it receives (frame_history,
# tap_feed), its options, and the live page: the web server (cpp-httplib) and the page's
# files, embedded. Depends on proto (the tap header) and common only: no MPI, no FreeType,
# not the compositor library. Not installed: helio-tap (cmd/helio_tap.cpp) is its one user.
helio_library_sources(HELIO_TAP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_tap STATIC ${HELIO_TAP_SOURCES})
helio_include_root(helio_tap tap)
target_link_libraries(helio_tap PUBLIC helio_proto helio_io Threads::Threads PRIVATE PkgConfig::HTTPLIB)
helio_embed(helio_tap helio_tap_page_html ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.html)
helio_embed(helio_tap helio_tap_page_js ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.js)
helio_embed(helio_tap helio_tap_page_css ${CMAKE_CURRENT_SOURCE_DIR}/tap_page.css)
helio_unit_tests(tap_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_tap PkgConfig::HTTPLIB)
