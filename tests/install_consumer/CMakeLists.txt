# A simulation code's build, outside heliograph: it finds the installed package and links it,
# from C++ and from C.
cmake_minimum_required(VERSION 3.25)
project(helio_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(heliograph REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE heliograph::heliograph)
add_executable(consumer_c consumer.c)
target_link_libraries(consumer_c PRIVATE heliograph::heliograph)
