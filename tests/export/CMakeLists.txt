find_package(GTest REQUIRED)
include(GoogleTest)

# MuJoCo (Debian libmujoco-dev 2.2 ships neither a CMake config nor a pkg-config file).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

add_executable(mujoco_oracle_tests mujoco_oracle_test.cpp)
target_include_directories(mujoco_oracle_tests SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_include_directories(mujoco_oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(mujoco_oracle_tests PRIVATE allmin_lib GTest::gtest_main allmin_warnings
                                                  ${MUJOCO_LIBRARY})
target_compile_definitions(mujoco_oracle_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(mujoco_oracle_tests DISCOVERY_TIMEOUT 30)
