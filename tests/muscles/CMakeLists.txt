find_package(GTest REQUIRED)
include(GoogleTest)
set(ALLMIN_TEST_DEFINITIONS ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(muscle_tests
  mtu_test.cpp
  mtu_batch_test.cpp
  activation_test.cpp
  equilibrium_test.cpp
  muscle_path_test.cpp
  vector_math_test.cpp
)
target_link_libraries(muscle_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings)
target_include_directories(muscle_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(muscle_tests PRIVATE ${ALLMIN_TEST_DEFINITIONS})
gtest_discover_tests(muscle_tests DISCOVERY_TIMEOUT 30)
