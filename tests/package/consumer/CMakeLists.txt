# An outside project that uses weldc's runtime through its installed CMake package.
cmake_minimum_required(VERSION 3.25)
project(weldc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(weldc 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE weldc::runtime)
