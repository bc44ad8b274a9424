find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(controllers_tests delay_buffer_test.cpp controllers_test.cpp allocation_test.cpp)
target_link_libraries(controllers_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings)
target_include_directories(controllers_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(controllers_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(controllers_tests DISCOVERY_TIMEOUT 30)
