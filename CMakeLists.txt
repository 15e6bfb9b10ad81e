cmake_minimum_required(VERSION 3.20)
project(tau4d VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Tests and benchmarks build by default only when tau4d is the top-level project.
set(TAU4D_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TAU4D_TOP_LEVEL ON)
endif()
option(TAU4D_BUILD_TESTS "Build the tests" ${TAU4D_TOP_LEVEL})
option(TAU4D_BUILD_BENCH "Build the benchmarks" ${TAU4D_TOP_LEVEL})
option(TAU4D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python module: AUTO builds it where pybind11-dev, python3-dev and python3-numpy are found
# (at top level); ON requires them; OFF skips it.
set(TAU4D_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set(TAU4D_BUILD_PYTHON OFF)
if(TAU4D_PYTHON STREQUAL "AUTO")
  if(TAU4D_TOP_LEVEL)
    find_package(Python3 COMPONENTS Interpreter Development NumPy QUIET)
    if(Python3_FOUND)  # pybind11 looks for Python itself otherwise
      find_package(pybind11 CONFIG QUIET)
    endif()
    if(Python3_FOUND AND pybind11_FOUND)
      set(TAU4D_BUILD_PYTHON ON)
    else()
      message(STATUS "tau4d: no Python module (pybind11-dev, python3-dev or python3-numpy missing)")
    endif()
  endif()
elseif(TAU4D_PYTHON)
  set(TAU4D_BUILD_PYTHON ON)
endif()
if(TAU4D_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static modules go into a shared extension
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# Debian's libfmt is built by g++; clang 14 mangles fmt 9's vformat_to<char> differently, so a clang
# build uses fmt header-only.
set(TAU4D_FMT fmt::fmt)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(TAU4D_FMT fmt::fmt-header-only)
endif()
find_package(NLopt CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Odeint (header-only), inside the dynamics module

# Warnings and sanitizer flags live on one internal interface target.
add_library(tau4d_options INTERFACE)
target_compile_features(tau4d_options INTERFACE cxx_std_20)
target_compile_options(tau4d_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(TAU4D_SANITIZE)
  target_compile_options(tau4d_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tau4d_options INTERFACE -fsanitize=address,undefined)
endif()

function(tau4d_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tau4d_${name} STATIC ${M_SOURCES})
  add_library(tau4d::${name} ALIAS tau4d_${name})
  target_include_directories(tau4d_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_compile_features(tau4d_${name} PUBLIC cxx_std_20)
  set_target_properties(tau4d_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY TAU4D_MODULES tau4d_${name})
  target_link_libraries(tau4d_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE tau4d_options ${M_PRIVATE_DEPS})
endfunction()

tau4d_module(core
  SOURCES src/core/random.cpp src/core/version.cpp src/core/parallel.cpp src/core/spatial_grid.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb)
find_package(Git QUIET)
set(TAU4D_GIT_REVISION "unknown")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE TAU4D_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
target_compile_definitions(tau4d_core PRIVATE TAU4D_VERSION="${PROJECT_VERSION}"
                           TAU4D_GIT_REVISION="${TAU4D_GIT_REVISION}")

tau4d_module(guidance
  SOURCES src/guidance/itaug_axis.cpp src/guidance/itaug_trajectory.cpp src/guidance/feedback_law.cpp
          src/guidance/terminal_polynomial.cpp
  PUBLIC_DEPS tau4d::core)

# The problem: scenarios, their generators and presets, and the goal assignment.
tau4d_module(problem
  SOURCES src/problem/scenario.cpp src/problem/generator.cpp src/problem/presets.cpp
          src/problem/swarm.cpp src/problem/assignment.cpp src/problem/auction_pairing.cpp
  PUBLIC_DEPS tau4d::core tau4d::guidance)

# The plan and its oracle (check_plan and its geometry): on the problem's types and core only,
# so `tau4d verify` trusts nothing of the simulation.
tau4d_module(plan
  SOURCES src/plan/plan_data.cpp src/plan/plan_check.cpp src/plan/hermite_segment.cpp
          src/plan/polynomial_pieces.cpp
  PUBLIC_DEPS tau4d::core tau4d::problem)

# The simulation: the paper's stages over one state, the APF, the cost and the broadcasts.
tau4d_module(sim
  SOURCES src/sim/simulation.cpp src/sim/simulation_stages.cpp src/sim/simulation_advance.cpp
          src/sim/simulation_account.cpp src/sim/stepped_simulation.cpp src/sim/simulation_plan.cpp
          src/sim/apf.cpp src/sim/comm_graph.cpp src/sim/conflicts.cpp src/sim/onset_window.cpp
          src/sim/broadcast.cpp src/sim/fleet_mission.cpp
  PUBLIC_DEPS tau4d::core tau4d::guidance tau4d::problem tau4d::plan)

# tau4d::world: the three together, for projects written before the split.
add_library(tau4d_world INTERFACE)
add_library(tau4d::world ALIAS tau4d_world)
set_target_properties(tau4d_world PROPERTIES EXPORT_NAME world)
target_link_libraries(tau4d_world INTERFACE tau4d::problem tau4d::plan tau4d::sim)
set_property(GLOBAL APPEND PROPERTY TAU4D_MODULES tau4d_world)

tau4d_module(learning
  SOURCES src/learning/mlp.cpp src/learning/wire_fitting.cpp src/learning/wolf_phc.cpp src/learning/wfnnq_agent.cpp src/learning/maql_model.cpp
  PUBLIC_DEPS tau4d::core)

tau4d_module(planners
  SOURCES src/planners/planner.cpp src/planners/itaug_planner.cpp src/planners/maql_planner.cpp
          src/planners/box_optimizer.cpp src/planners/drho_planner.cpp src/planners/repair.cpp src/planners/priority_plan.cpp src/planners/registry.cpp
          src/planners/event_trigger.cpp src/planners/candidate_plans.cpp src/planners/plan_request.cpp src/planners/maql_shield.cpp src/planners/maql_trainer.cpp
  PUBLIC_DEPS tau4d::core tau4d::guidance tau4d::world tau4d::learning
  PRIVATE_DEPS NLopt::nlopt)

tau4d_module(dynamics
  SOURCES src/dynamics/reference.cpp src/dynamics/quadrotor.cpp src/dynamics/fixedwing.cpp
          src/dynamics/mixer.cpp src/dynamics/quadrotor_model.cpp src/dynamics/se3_controller.cpp
  PUBLIC_DEPS tau4d::core
  PRIVATE_DEPS Boost::headers)

tau4d_module(experiments
  SOURCES src/experiments/training.cpp src/experiments/evaluation.cpp src/experiments/tracking.cpp
          src/experiments/campaign.cpp src/experiments/paper.cpp
  PUBLIC_DEPS tau4d::planners tau4d::dynamics
  PRIVATE_DEPS TBB::tbb ${TAU4D_FMT})

# The JSON reading and writing helpers (nlohmann::json underneath, and simdjson for the large
# plan files) that io and results share; internal: its headers are not installed.
find_package(simdjson CONFIG REQUIRED)
tau4d_module(json
  SOURCES src/json/json_util.cpp src/json/fast_json.cpp src/json/object_stream.cpp
  PUBLIC_DEPS tau4d::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json simdjson::simdjson)
target_include_directories(tau4d_json PRIVATE ${PROJECT_SOURCE_DIR}/src/json)

tau4d_module(io
  SOURCES src/io/scenario_io.cpp src/io/config_io.cpp src/io/plan_io.cpp
          src/io/files.cpp src/io/maql_json.cpp src/io/model_io.cpp src/io/export_io.cpp
          src/io/mcap_writer.cpp src/io/config_table.cpp src/io/yaw_policy.cpp
  PUBLIC_DEPS tau4d::core tau4d::world tau4d::learning tau4d::planners
  PRIVATE_DEPS tau4d_json nlohmann_json::nlohmann_json simdjson::simdjson ${TAU4D_FMT})
target_include_directories(tau4d_io PRIVATE ${PROJECT_SOURCE_DIR}/src/json ${PROJECT_BINARY_DIR}/generated)
# MCAP: zstd chunks (libzstd-dev), CRC-32 from Boost.CRC, and Foxglove's SceneUpdate JSON schema
# (src/io/schemas, refreshed by scripts/foxglove-schema.sh) embedded as a string.
find_package(zstd CONFIG REQUIRED)
target_link_libraries(tau4d_io PRIVATE zstd::libzstd_shared Boost::headers)
file(READ ${PROJECT_SOURCE_DIR}/src/io/schemas/foxglove.SceneUpdate.json TAU4D_SCENE_UPDATE_SCHEMA)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/scene_update_schema.hpp CONTENT
  "#pragma once\n// Generated by CMake from src/io/schemas/foxglove.SceneUpdate.json.\nnamespace tau4d::io {\ninline constexpr const char* kSceneUpdateSchema = R\"schema(@TAU4D_SCENE_UPDATE_SCHEMA@)schema\";\n}  // namespace tau4d::io\n" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/schemas/foxglove.SceneUpdate.json)

# The experiments' result files (evaluation, track, campaign, train log) and the HTML report:
# above experiments, on io's JSON helpers.
tau4d_module(results
  SOURCES src/results/eval_io.cpp src/results/track_io.cpp src/results/campaign_io.cpp
          src/results/trainlog_io.cpp src/results/report_io.cpp
          src/results/paper_io.cpp
  PUBLIC_DEPS tau4d::io tau4d::experiments
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${TAU4D_FMT})
target_include_directories(tau4d_results PRIVATE ${PROJECT_SOURCE_DIR}/src/json)
target_link_libraries(tau4d_results PRIVATE tau4d_json)

set_source_files_properties(src/results/report_io.cpp PROPERTIES COMPILE_DEFINITIONS
  "TAU4D_REPORT_BUNDLE_PATH=\"${PROJECT_SOURCE_DIR}/report/web/dist/report.js\"")

add_executable(tau4d apps/cli/main.cpp apps/cli/ranks.cpp apps/cli/cli_common.cpp
  apps/cli/commands/commands.cpp apps/cli/commands/generate.cpp apps/cli/commands/validate.cpp
  apps/cli/commands/plan.cpp apps/cli/commands/train.cpp apps/cli/commands/evaluate.cpp
  apps/cli/commands/paper.cpp apps/cli/commands/track.cpp apps/cli/commands/verify.cpp
  apps/cli/commands/export.cpp apps/cli/commands/campaign.cpp apps/cli/commands/fleet.cpp
  apps/cli/commands/report.cpp)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of a campaign's model (libssl-dev)
target_link_libraries(tau4d PRIVATE tau4d_options tau4d::results tau4d::io tau4d::experiments tau4d::planners tau4d::world CLI11::CLI11 OpenSSL::Crypto ${TAU4D_FMT})

# The built-in default model of `plan --planner maql` without --model: trained by the build with
# the project's own recipe (scripts/mix-model.sh: the campaign's mix, configs/train-mixed.json,
# seed 1; deterministic), beside the program (build/default-model.json, share/tau4d when
# installed) and the Python package. About 30 s of one core.
option(TAU4D_DEFAULT_MODEL "Train the built-in default tau-MAQL model at build time" ON)
if(TAU4D_DEFAULT_MODEL)
  set(TAU4D_DEFAULT_MODEL_FILE ${CMAKE_BINARY_DIR}/default-model.json)
  add_custom_command(OUTPUT ${TAU4D_DEFAULT_MODEL_FILE}
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/mix-model.sh $<TARGET_FILE:tau4d> ${TAU4D_DEFAULT_MODEL_FILE} 1
    DEPENDS tau4d ${PROJECT_SOURCE_DIR}/scripts/mix-model.sh ${PROJECT_SOURCE_DIR}/configs/train-mixed.json
    COMMENT "Training the built-in default tau-MAQL model (scripts/mix-model.sh, seed 1)")
  add_custom_target(tau4d_default_model ALL DEPENDS ${TAU4D_DEFAULT_MODEL_FILE})
endif()

# The DDS fleet (tau4d agent, tau4d fleet) on Cyclone DDS, when it is installed. Its messages
# are generated from idl/ by Cyclone's idlc (C code, hence the C language). The module belongs
# to the program, not to the installed library.
option(TAU4D_WITH_DDS "Build the DDS fleet (needs cyclonedds-dev and cyclonedds-tools)" ON)
if(TAU4D_WITH_DDS)
  find_package(CycloneDDS QUIET)
  find_program(TAU4D_IDLC idlc)  # Debian's cyclonedds-tools
  if(CycloneDDS_FOUND AND (TAU4D_IDLC OR TARGET CycloneDDS::idlc))
    enable_language(C)
    idlc_generate(TARGET tau4d_dds_messages FILES idl/tau4d_msgs.idl idl/px4_msgs.idl
                  DEFAULT_EXTENSIBILITY final)
    add_library(tau4d_fleet STATIC src/fleet/dds_bus.cpp src/fleet/agent.cpp src/fleet/fleet.cpp src/fleet/px4_offboard.cpp)
    target_include_directories(tau4d_fleet PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src/fleet)
    target_link_libraries(tau4d_fleet PUBLIC tau4d::world tau4d::io
                          PRIVATE tau4d_options tau4d_dds_messages CycloneDDS::ddsc ${TAU4D_FMT})
    target_link_libraries(tau4d PRIVATE tau4d_fleet)
    target_compile_definitions(tau4d PRIVATE TAU4D_WITH_DDS)
  else()
    message(STATUS "tau4d: Cyclone DDS or its idlc not found: no tau4d agent / tau4d fleet")
  endif()
endif()

# Campaigns across the ranks of mpirun (OpenMPI), when it is installed.
option(TAU4D_WITH_MPI "Split campaigns over MPI ranks (needs libopenmpi-dev)" ON)
if(TAU4D_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(tau4d PRIVATE MPI::MPI_CXX)
    target_compile_definitions(tau4d PRIVATE TAU4D_WITH_MPI)
  endif()
endif()

# The report's web bundle (three.js + figures), built by esbuild when npm and the web part's
# node_modules are there (scripts/install-deps.sh runs npm ci).
find_program(TAU4D_NPM npm)
set(TAU4D_WEB ${PROJECT_SOURCE_DIR}/report/web)
if(TAU4D_NPM AND EXISTS ${TAU4D_WEB}/node_modules)
  add_custom_command(OUTPUT ${TAU4D_WEB}/dist/report.js
    COMMAND ${TAU4D_NPM} run --silent build
    WORKING_DIRECTORY ${TAU4D_WEB}
    DEPENDS ${TAU4D_WEB}/src/main.js ${TAU4D_WEB}/package.json ${TAU4D_WEB}/package-lock.json
    COMMENT "Bundling the report's web part with esbuild")
  add_custom_target(report_bundle ALL DEPENDS ${TAU4D_WEB}/dist/report.js)
endif()

# Install and export: find_package(tau4d) gives tau4d::core ... tau4d::io, tau4d::results.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(tau4d_modules GLOBAL PROPERTY TAU4D_MODULES)
install(TARGETS ${tau4d_modules} tau4d_options EXPORT tau4dTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tau4d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TAU4D_DEFAULT_MODEL)
  install(FILES ${TAU4D_DEFAULT_MODEL_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/tau4d)
endif()
install(DIRECTORY include/tau4d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tau4dTargets NAMESPACE tau4d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tau4d)
configure_package_config_file(cmake/tau4dConfig.cmake.in ${CMAKE_BINARY_DIR}/tau4dConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tau4d)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tau4dConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tau4dConfig.cmake ${CMAKE_BINARY_DIR}/tau4dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tau4d)

if(TAU4D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()
if(TAU4D_BUILD_BENCH AND NOT TAU4D_SANITIZE)
  add_subdirectory(bench)
endif()

# The Python package: build/python/tau4d (the pure-Python part copied beside the extension).
if(TAU4D_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development NumPy REQUIRED)
  set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(tau4d_python python/tau4d_module.cpp)
  target_link_libraries(tau4d_python PRIVATE tau4d_options tau4d::results tau4d::io tau4d::experiments
                                             tau4d::planners tau4d::world)
  set_target_properties(tau4d_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/tau4d)
  file(GLOB TAU4D_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/tau4d/*.py)
  foreach(py ${TAU4D_PY_SOURCES})
    get_filename_component(py_name ${py} NAME)
    configure_file(${py} ${CMAKE_BINARY_DIR}/python/tau4d/${py_name} COPYONLY)
  endforeach()
  if(TAU4D_DEFAULT_MODEL)  # the default model beside the package, for plan(planner="maql")
    add_custom_command(TARGET tau4d_default_model POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy ${TAU4D_DEFAULT_MODEL_FILE} ${CMAKE_BINARY_DIR}/python/tau4d/)
  endif()
endif()
