find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tau4d_tests
  property_main.cpp test_guidance.cpp test_world.cpp test_io.cpp test_cli.cpp test_trust.cpp test_oracle.cpp test_writes.cpp test_planners.cpp test_golden.cpp test_learning.cpp test_maql.cpp test_drho.cpp test_dynamics.cpp test_scale.cpp test_flyable.cpp test_export.cpp test_fleet.cpp test_front_door.cpp test_ros2_messages.cpp test_priority.cpp test_plan_reader.cpp)
target_link_libraries(tau4d_tests PRIVATE tau4d_options tau4d::guidance tau4d::world tau4d::planners tau4d::learning tau4d::experiments tau4d::dynamics
  tau4d::io tau4d::results nlohmann_json::nlohmann_json GTest::gtest)
target_include_directories(tau4d_tests PRIVATE ${PROJECT_SOURCE_DIR}/testing  # small_model.hpp
  ${PROJECT_SOURCE_DIR}/src/json)  # object_stream.hpp: the plan reader's pieces
target_compile_definitions(tau4d_tests PRIVATE TAU4D_BIN="$<TARGET_FILE:tau4d>" TAU4D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tau4d_tests tau4d)
if(TAU4D_WITH_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(tau4d_tests PRIVATE TAU4D_TEST_MPI)
endif()

set(TAU4D_TEST_CASES 2000 CACHE STRING "random cases per property test (CI: 100000)")
gtest_discover_tests(tau4d_tests
  EXTRA_ARGS --cases ${TAU4D_TEST_CASES}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)

# The Python module's tests and examples (python3 -m unittest), when the module is built.
if(TAU4D_BUILD_PYTHON)
  add_test(NAME python.unittest
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.unittest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TAU4D_BIN=$<TARGET_FILE:tau4d>")
endif()

# The DDS fleet end to end (tau4d fleet over Cyclone DDS on loopback), when it is built.
if(TARGET tau4d_fleet)
  add_executable(tau4d_fleet_tests test_dds_fleet.cpp)
  target_include_directories(tau4d_fleet_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/fleet)
  target_link_libraries(tau4d_fleet_tests PRIVATE tau4d_options tau4d_fleet tau4d_dds_messages
    CycloneDDS::ddsc nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  # A PX4 vehicle's offboard topics, decoded by types written from px4_msgs' field lists.
  idlc_generate(TARGET tau4d_px4_listener_messages FILES px4_listener/px4_msgs_v1_15.idl
                DEFAULT_EXTENSIBILITY final)
  add_executable(tau4d_px4_listener px4_listener/px4_listener.cpp)
  target_link_libraries(tau4d_px4_listener PRIVATE tau4d_options tau4d_px4_listener_messages
                        CycloneDDS::ddsc)
  target_compile_definitions(tau4d_fleet_tests PRIVATE TAU4D_BIN="$<TARGET_FILE:tau4d>"
    TAU4D_PX4_LISTENER="$<TARGET_FILE:tau4d_px4_listener>")
  add_dependencies(tau4d_fleet_tests tau4d tau4d_px4_listener)
  gtest_discover_tests(tau4d_fleet_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
