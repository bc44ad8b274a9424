# Google Benchmark suite: `build/bench/allmin_bench` (see bench/README.md).
find_package(Simbody CONFIG QUIET)
# MuJoCo (Debian libmujoco-dev 2.2 ships neither a CMake config nor a pkg-config file).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)

add_executable(allmin_bench dynamics_bench.cpp muscles_bench.cpp simulation_bench.cpp
  scenario_bench.cpp passive_motion.cpp)
target_link_libraries(allmin_bench PRIVATE allmin_io benchmark::benchmark_main allmin_warnings)
target_include_directories(allmin_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(allmin_bench PRIVATE ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  ALLMIN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

if(Simbody_FOUND)
  # The peer, in the same executable so both are measured in the same run. Simbody 3.7's
  # headers need C++17 (see tests/multibody/CMakeLists.txt).
  target_sources(allmin_bench PRIVATE simbody_peer_bench.cpp)
  set_source_files_properties(simbody_peer_bench.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
  target_include_directories(allmin_bench SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(allmin_bench PRIVATE ${Simbody_LIBRARIES})
endif()

if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  # MuJoCo 2.2 on the MJCF export, in the same executable (mujoco_peer_bench.cpp).
  target_sources(allmin_bench PRIVATE mujoco_peer_bench.cpp)
  target_include_directories(allmin_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(allmin_bench PRIVATE ${MUJOCO_LIBRARY})
endif()

# The accuracy-cost curve (bench/README.md): max joint-angle error against a tight-tolerance
# reference (cached under the build folder) versus wall time, per integrator and tolerance.
find_package(CLI11 REQUIRED)
add_executable(allmin_accuracy_cost accuracy_cost.cpp)
target_link_libraries(allmin_accuracy_cost PRIVATE allmin_io CLI11::CLI11 allmin_warnings)
target_compile_definitions(allmin_accuracy_cost PRIVATE
  ALLMIN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  ALLMIN_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ALLMIN_DEFAULT_CACHE_DIR="${PROJECT_BINARY_DIR}/accuracy-reference")

# Scaling with muscles, DoFs and a batch of runs over threads (bench/README.md).
find_package(Threads REQUIRED)
add_executable(allmin_scaling_bench scaling_bench.cpp)
target_link_libraries(allmin_scaling_bench PRIVATE allmin_io benchmark::benchmark_main
  Threads::Threads allmin_warnings)
target_include_directories(allmin_scaling_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(allmin_scaling_bench PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  ALLMIN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

if(ALLMIN_TESTS)
  # Smoke tests only (the measurements are for scripts/bench, not CI): the tools start.
  add_test(NAME bench_accuracy_cost_help COMMAND allmin_accuracy_cost --help)
  add_test(NAME bench_scaling_starts COMMAND allmin_scaling_bench
           --benchmark_filter=BM_RhsDofs/5/1 --benchmark_min_time=0.01)
endif()
