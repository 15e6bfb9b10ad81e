# A project that uses an installed tau4d, as a user's would: the test command configures it
# against the install tree, builds it and runs it. Its source is the README's C++ example (the
# block after <!-- cpp-example -->), so the README cannot show code that does not build.
cmake_minimum_required(VERSION 3.20)
project(tau4d_consumer LANGUAGES CXX)
find_package(tau4d 0.3 CONFIG REQUIRED)
file(READ "${CMAKE_CURRENT_LIST_DIR}/../../README.md" readme)
string(FIND "${readme}" "<!-- cpp-example -->" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md has no <!-- cpp-example --> block")
endif()
string(SUBSTRING "${readme}" ${at} -1 tail)
string(REGEX MATCH "```cpp\n(.*)" block "${tail}")
string(FIND "${CMAKE_MATCH_1}" "```" end)
string(SUBSTRING "${CMAKE_MATCH_1}" 0 ${end} example)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/main.cpp" "${example}")
add_executable(consumer "${CMAKE_CURRENT_BINARY_DIR}/main.cpp")
target_link_libraries(consumer PRIVATE tau4d::io)
