find_package(GTest REQUIRED)
include(GoogleTest)

# MuJoCo (Debian libmujoco-dev 2.2 ships neither a CMake config nor a pkg-config file).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

add_executable(mujoco_oracle_tests mujoco_oracle_test.cpp)
target_include_directories(mujoco_oracle_tests SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_include_directories(mujoco_oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(mujoco_oracle_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings
                                                  ${MUJOCO_LIBRARY})
target_compile_definitions(mujoco_oracle_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(mujoco_oracle_tests DISCOVERY_TIMEOUT 30)

# The .osim export read into Simbody (the engine under OpenSim) with tinyxml2. Simbody 3.7's
# headers do not compile as C++20 (see tests/multibody/CMakeLists.txt): C++17.
find_package(Simbody REQUIRED CONFIG)
find_package(tinyxml2 REQUIRED CONFIG)
add_executable(osim_simbody_tests osim_simbody_test.cpp)
set_target_properties(osim_simbody_tests PROPERTIES CXX_STANDARD 17)
target_include_directories(osim_simbody_tests SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_include_directories(osim_simbody_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(osim_simbody_tests PRIVATE allmin_io GTest::gtest_main allmin_warnings
                                                 ${Simbody_LIBRARIES} tinyxml2::tinyxml2)
target_compile_definitions(osim_simbody_tests PRIVATE
  ALLMIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(osim_simbody_tests DISCOVERY_TIMEOUT 30)
