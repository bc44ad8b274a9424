find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(scenario_tests csv_test.cpp determinism_test.cpp diagnostics_test.cpp overrides_test.cpp
                              volunteer_test.cpp runaway_test.cpp
                              results_schema_test.cpp
                              sections_test.cpp)
target_link_libraries(scenario_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings)
target_include_directories(scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(scenario_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  ALLMIN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  ALLMIN_CLI="$<TARGET_FILE:allmin_cli>")  # diagnostics_test: `allmin simulate --strict`
add_dependencies(scenario_tests allmin_cli)
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT 30)

# Replaces the global operator new to count allocations: a binary of its own.
add_executable(scenario_allocation_tests run_loop_allocation_test.cpp)
target_link_libraries(scenario_allocation_tests PRIVATE allmin_io GTest::gtest_main
                                                        allmin_warnings)
target_include_directories(scenario_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(scenario_allocation_tests PRIVATE
  ALLMIN_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(scenario_allocation_tests DISCOVERY_TIMEOUT 30)
