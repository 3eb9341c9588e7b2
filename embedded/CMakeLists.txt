# The embedded mode's glue: the compositor running as a thread of simulation rank 0. It is the
# one library that links both sim_side and compositor (ARCHITECTURE.md).
add_library(helio_embedded STATIC embedded_compositor.cpp)
helio_include_root(helio_embedded embedded)
target_link_libraries(helio_embedded PUBLIC helio_sim_side helio_compositor PRIVATE cppzmq Threads::Threads)
