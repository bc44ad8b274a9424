# Fuzz targets (docs/reliability.md, "Fuzzing"): one LLVMFuzzerTestOneInput per file
# <target>_fuzz.cpp. With ALLMIN_FUZZ (clang, a build of its own: scripts/fuzz) each becomes a
# libFuzzer program fuzz_<target>; in the normal build each becomes fuzz_replay_<target>, the
# same source with replay_main.cpp, which CTest runs on the target's regression files
# (tests/fuzz/<target>/) and its seed corpus.
set(ALLMIN_FUZZ_TARGETS model scenario results csv)
set(ALLMIN_FUZZ_TEST_MODEL "${PROJECT_SOURCE_DIR}/tests/data/good/two_link_arm.yaml")

# Helpers, and `allmin mtu`'s reader (cli/mtu.cpp; cli/muscles.cpp has its name_hint).
add_library(allmin_fuzz_support STATIC fuzz_support.cpp ${PROJECT_SOURCE_DIR}/src/cli/mtu.cpp
                                       ${PROJECT_SOURCE_DIR}/src/cli/muscles.cpp)
target_include_directories(allmin_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(allmin_fuzz_support PUBLIC allmin_io yaml-cpp nlohmann_json::nlohmann_json
                                          PRIVATE allmin_warnings)

# The seed corpus of each target: the repository's files of its kind and fuzz/seeds/<target>.
set(ALLMIN_FUZZ_SEEDS_model ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/tests/data/good
                            ${PROJECT_SOURCE_DIR}/tests/data/bad)
set(ALLMIN_FUZZ_SEEDS_scenario ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/seeds/scenario)
set(ALLMIN_FUZZ_SEEDS_results ${CMAKE_CURRENT_SOURCE_DIR}/seeds/results)
set(ALLMIN_FUZZ_SEEDS_csv ${CMAKE_CURRENT_SOURCE_DIR}/seeds/csv)

foreach(target ${ALLMIN_FUZZ_TARGETS})
  if(ALLMIN_FUZZ)
    set(exe fuzz_${target})
    add_executable(${exe} ${target}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_replay_${target})
    add_executable(${exe} ${target}_fuzz.cpp replay_main.cpp)
    set(inputs ${ALLMIN_FUZZ_SEEDS_${target}})
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/${target})
      list(PREPEND inputs ${PROJECT_SOURCE_DIR}/tests/fuzz/${target})
    endif()
    add_test(NAME fuzz_replay_${target} COMMAND ${exe} ${inputs})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(${exe} PRIVATE allmin_fuzz_support allmin_warnings)
  target_compile_definitions(${exe} PRIVATE ALLMIN_FUZZ_TEST_MODEL="${ALLMIN_FUZZ_TEST_MODEL}")
endforeach()
