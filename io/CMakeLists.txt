# Small helpers, standard library only, that both the compositor daemon and helio-tap use:
# writing a file atomically, the group's per-rank endpoints and the loopback check. Here
# rather than in proto/ (which holds wire formats only) or compositor/ (which helio-tap must
# not link: MPI, FreeType).
helio_library_sources(HELIO_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(helio_io STATIC ${HELIO_COMMON_SOURCES})
helio_include_root(helio_io io)
# atomic_file's tests also write real PNGs through the compositor's writer (a libpng failure
# midway must keep the old file), hence helio_compositor here.
helio_unit_tests(io_tests ${CMAKE_CURRENT_SOURCE_DIR} helio_io helio_compositor PNG::PNG)
