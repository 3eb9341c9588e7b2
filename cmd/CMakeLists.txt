# Programs a user runs, each linking only the libraries it uses (the name is the file's, with
# '-' for '_').
add_executable(helio-compositor helio_compositor.cpp)  # the MPI daemon
target_link_libraries(helio-compositor PRIVATE helio_compositor)
add_executable(helio-tap helio_tap.cpp)  # watches the live tap: no MPI, no FreeType
target_link_libraries(helio-tap PRIVATE helio_tap cppzmq)
add_executable(helio-config helio_config.cpp)
target_link_libraries(helio-config PRIVATE helio_sim_side)
add_executable(helio-preview helio_preview.cpp)  # draws the overlay: the compositor's rasterizer
target_link_libraries(helio-preview PRIVATE helio_sim_side helio_compositor)
add_executable(helio-colormaps helio_colormaps.cpp)
target_link_libraries(helio-colormaps PRIVATE helio_sim_side helio_compositor)
add_executable(helio-demo helio_demo.cpp)  # the demo simulation (examples/), compositor embedded or not
target_link_libraries(helio-demo PRIVATE helio_demo_core helio_embedded helio_sim_side MPI::MPI_CXX)
