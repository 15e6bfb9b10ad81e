# A project that uses an installed tau4d, as a user's would: the test command configures it
# against the install tree, builds it and runs it.
cmake_minimum_required(VERSION 3.20)
project(tau4d_consumer LANGUAGES CXX)
find_package(tau4d 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tau4d::planners)
