add_subdirectory(model)
add_subdirectory(multibody)
add_subdirectory(muscles)
add_subdirectory(simulation)
add_subdirectory(controllers)
add_subdirectory(export)
add_subdirectory(scenario)

if(ALLMIN_PYTHON)
  # The pytest suite (Debian's python3-pytest, for the interpreter the module is built for).
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                               ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${ALLMIN_PYTHONPATH};ALLMIN_CLI=$<TARGET_FILE:allmin_cli>;ALLMIN_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
endif()

# The HTML viewer in Debian's headless Chromium (playwright-core from viewer/node_modules).
find_program(ALLMIN_NODE node REQUIRED)
add_test(NAME viewer_browser
         COMMAND ${ALLMIN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_browser_test.mjs
                 $<TARGET_FILE:allmin_cli> ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser)
set_tests_properties(viewer_browser PROPERTIES TIMEOUT 300)
