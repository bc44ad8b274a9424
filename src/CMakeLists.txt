# The allmin libraries, by layer (docs/architecture.md); every include points down.
#
# allmin_engine: the computation, no YAML and no files. Folders follow the seed's sections:
# math/ (spatial algebra, numeric helpers), model/ (section 4: Model, Data, the muscle
# parameter list), multibody/ (1), joint_limits/ (2), muscles/ (3), contact/, belts/, loads/,
# controllers/, simulation/ (eqs. 1-9 together: environment, state, right-hand side,
# integrators, the stepping Simulation).
add_library(allmin_engine
  math/vector_math.cpp
  model/model.cpp
  model/data.cpp
  multibody/kinematics.cpp
  multibody/dynamics.cpp
  multibody/applied_loads.cpp
  multibody/root_motion.cpp
  joint_limits/joint_limits.cpp
  muscles/mtu.cpp
  muscles/mtu_batch.cpp
  muscles/activation.cpp
  muscles/muscle_path.cpp
  muscles/muscle_forces.cpp
  muscles/equilibrium.cpp
  contact/contact.cpp
  belts/belt.cpp
  controllers/delay_buffer.cpp
  controllers/controller.cpp
  controllers/lambda_controller.cpp
  controllers/reflex_controller.cpp
  controllers/controller_spec.cpp
  loads/prescribed_loads.cpp
  simulation/environment.cpp
  simulation/rest_state.cpp
  simulation/rhs.cpp
  simulation/integrator.cpp
  simulation/integrator_names.cpp
  simulation/serial_vector_ops.cpp
  simulation/block_schur_solver.cpp
  simulation/jacobian.cpp
  simulation/simulation.cpp
  simulation/settle.cpp
)
# Public headers in include/allmin/<folder>/, the library's own in src/<folder>/.
target_include_directories(allmin_engine PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(allmin_engine PUBLIC Eigen3::Eigen PRIVATE Boost::headers allmin_warnings
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
# glibc's vector math library (libmvec): four sin, cos or exp per call in the AVX2 build
# (math/vector_math.cpp); without it the scalar libm calls are used.
if(ALLMIN_HAVE_X86_64_V3)
  find_library(ALLMIN_LIBMVEC mvec)
  if(ALLMIN_LIBMVEC)
    target_link_libraries(allmin_engine PRIVATE ${ALLMIN_LIBMVEC})
    set_source_files_properties(math/vector_math.cpp PROPERTIES COMPILE_DEFINITIONS ALLMIN_USE_LIBMVEC)
  endif()
endif()
# The integrators' vector kernels round exactly as SUNDIALS' own (no fused multiply-add), so
# replacing them changes no result (simulation/serial_vector_ops.hpp).
set_source_files_properties(simulation/serial_vector_ops.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Without AVX (no x86-64-v3), GCC warns that passing the muscle stage's four-lane vectors by
# value changes the ABI; they never leave muscles/mtu_batch.cpp (internal linkage).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(muscles/mtu_batch.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
endif()

# allmin_io: files in and out. model_file/ (parse -> spec -> compile -> Model), io/ (CSV,
# InputError), export/ (MJCF, OpenSim), validation/ (allmin validate), scenario/ (scenario
# files, the run and its results folder), viewer/ (the HTML page).
add_library(allmin_io
  model_file/model_error.cpp
  model_file/yaml_reader.cpp
  model_file/parse_model.cpp
  model_file/compile_model.cpp
  scenario/scenario.cpp
  scenario/overrides.cpp
  scenario/section_helpers.cpp
  scenario/setup_sections.cpp
  scenario/stimulation_section.cpp
  scenario/contacts_section.cpp
  scenario/belts_section.cpp
  scenario/run.cpp
  scenario/results_schema.cpp
  scenario/recorder.cpp
  scenario/results_writer.cpp
  scenario/controllers_section.cpp
  scenario/diagnostics.cpp
  io/csv.cpp
  io/output_file.cpp
  viewer/results_folder.cpp
  viewer/viewer_page.cpp
  export/export_common.cpp
  export/mjcf_export.cpp
  export/osim_export.cpp
  validation/human_reference.cpp
  validation/validation.cpp
  validation/validation_common.cpp
  validation/validation_curves.cpp
  validation/report_json.cpp
)
target_include_directories(allmin_io PUBLIC ${PROJECT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(allmin_io PUBLIC allmin_engine
                                PRIVATE yaml-cpp nlohmann_json::nlohmann_json allmin_warnings)
target_compile_definitions(allmin_io PRIVATE
  ALLMIN_SOURCE_MODEL_DIR="${ALLMIN_SOURCE_MODEL_DIR}"
  ALLMIN_INSTALL_MODEL_DIR="${ALLMIN_INSTALL_MODEL_DIR}")
set_source_files_properties(viewer/viewer_page.cpp PROPERTIES
  COMPILE_DEFINITIONS ALLMIN_VIEWER_BUILD_DIR="${ALLMIN_VIEWER_BUILD_DIR}")

add_executable(allmin_cli cli/main.cpp cli/info.cpp cli/mtu.cpp cli/muscles.cpp cli/simulate.cpp
  cli/view.cpp cli/plot.cpp cli/export.cpp cli/validate.cpp)
set_target_properties(allmin_cli PROPERTIES OUTPUT_NAME allmin RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(allmin_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # cli/commands.hpp
target_link_libraries(allmin_cli PRIVATE allmin_io CLI11::CLI11 nlohmann_json::nlohmann_json allmin_warnings)

install(TARGETS allmin_cli allmin_engine allmin_io)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/allmin TYPE INCLUDE)
