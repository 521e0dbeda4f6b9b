# Builds a consumer of the installed gap8sim package: find_package(gap8sim) + gap8sim::gap8sim.
cmake_minimum_required(VERSION 3.25)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(gap8sim REQUIRED)
add_executable(c main.cpp)
target_link_libraries(c PRIVATE gap8sim::gap8sim)
