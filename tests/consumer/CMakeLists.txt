# A tiny project that uses an installed drape through find_package, as a user's project would.
cmake_minimum_required(VERSION 3.22)
project(drape_consumer LANGUAGES CXX)
find_package(drape REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE drape::drape)
