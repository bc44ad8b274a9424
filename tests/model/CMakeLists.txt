find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(model_tests
  load_model_test.cpp
  bad_model_test.cpp
  bundled_model_test.cpp
  muscle_parameters_test.cpp
  input_text_test.cpp
)
target_link_libraries(model_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings)
target_include_directories(model_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(model_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  ALLMIN_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 30)
