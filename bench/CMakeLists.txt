find_package(benchmark REQUIRED)
add_executable(tau4d_bench bench_guidance.cpp bench_learning.cpp bench_drho.cpp bench_dynamics.cpp
                           bench_decisions.cpp)
target_link_libraries(tau4d_bench PRIVATE tau4d_options tau4d::guidance tau4d::world tau4d::planners tau4d::learning tau4d::dynamics
                      tau4d::experiments tau4d::io benchmark::benchmark)
target_include_directories(tau4d_bench PRIVATE ${PROJECT_SOURCE_DIR}/testing)  # small_model.hpp
target_compile_definitions(tau4d_bench PRIVATE TAU4D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # configs/

# The fleet-scale sweep: full plans at N = 10, 100, 1,000 and the fitted growth exponents.
add_executable(tau4d_scale_sweep bench_scale.cpp)
target_link_libraries(tau4d_scale_sweep PRIVATE tau4d_options tau4d::world tau4d::planners tau4d::experiments tau4d::io benchmark::benchmark)
