find_package(GTest REQUIRED)
find_package(Simbody REQUIRED CONFIG)
include(GoogleTest)

set(ALLMIN_TEST_DEFINITIONS ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(multibody_tests
  kinematics_test.cpp
  dynamics_test.cpp
  joint_limits_test.cpp
  root_motion_test.cpp
)
target_link_libraries(multibody_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings)
target_include_directories(multibody_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(multibody_tests PRIVATE ${ALLMIN_TEST_DEFINITIONS})
gtest_discover_tests(multibody_tests DISCOVERY_TIMEOUT 30)

# Simbody, the independent oracle. Its 3.7 headers do not compile as C++20 (ambiguous
# rewritten operator==), so this test alone is C++17; its headers are not ours to warn about.
add_executable(simbody_oracle_tests simbody_oracle_test.cpp)
set_target_properties(simbody_oracle_tests PROPERTIES CXX_STANDARD 17)
target_include_directories(simbody_oracle_tests SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(simbody_oracle_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings
                                                   ${Simbody_LIBRARIES})
target_include_directories(simbody_oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(simbody_oracle_tests PRIVATE ${ALLMIN_TEST_DEFINITIONS})
gtest_discover_tests(simbody_oracle_tests DISCOVERY_TIMEOUT 30)
