# The Python module `allmin`, built for Debian's /usr/bin/python3 (which has numpy and pytest);
# the `python3` first on PATH may be another interpreter without Debian's packages.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_allmin MODULE module.cpp numpy_helpers.cpp bind_model.cpp bind_data.cpp
                    bind_muscles.cpp bind_simulation.cpp bind_scenario.cpp
                    bind_results.cpp)
target_link_libraries(_allmin PRIVATE allmin_io yaml-cpp nlohmann_json::nlohmann_json allmin_warnings)
set_target_properties(_allmin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/allmin)
configure_file(allmin/__init__.py ${PROJECT_BINARY_DIR}/python/allmin/__init__.py COPYONLY)
configure_file(allmin/plot.py ${PROJECT_BINARY_DIR}/python/allmin/plot.py COPYONLY)
configure_file(allmin/results.py ${PROJECT_BINARY_DIR}/python/allmin/results.py COPYONLY)
configure_file(allmin/validation_plots.py ${PROJECT_BINARY_DIR}/python/allmin/validation_plots.py COPYONLY)

# `allmin plot` runs `python3 -m allmin.plot` with this interpreter and the built module.
target_compile_definitions(allmin_cli PRIVATE ALLMIN_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
                                              ALLMIN_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")

set(ALLMIN_PYTHONPATH ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
