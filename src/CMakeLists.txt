# The allmin library. Folders follow the seed's sections: model/ (section 4, model parameters,
# and the model file loader, Model and Data), multibody/ (1), joint_limits/ (2),
# muscles/ (3), simulation/ (eqs. 1-9 together: state, right-hand side,
# integrators); math/ holds spatial algebra and small numeric helpers.
add_library(allmin_lib
  math/vector_math.cpp
  model/model.cpp
  model/model_error.cpp
  model/yaml_reader.cpp
  model/parse_model.cpp
  model/compile_model.cpp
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
  simulation/serial_vector_ops.cpp
  simulation/block_schur_solver.cpp
  simulation/jacobian.cpp
  simulation/simulation.cpp
  scenario/scenario.cpp
  scenario/section_helpers.cpp
  scenario/setup_sections.cpp
  scenario/stimulation_section.cpp
  scenario/contacts_section.cpp
  scenario/run.cpp
  scenario/results_schema.cpp
  scenario/recorder.cpp
  scenario/results_writer.cpp
  scenario/controllers_section.cpp
  io/csv.cpp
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
set_target_properties(allmin_lib PROPERTIES OUTPUT_NAME allmin)
target_include_directories(allmin_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(allmin_lib PUBLIC Eigen3::Eigen PRIVATE yaml-cpp Boost::headers nlohmann_json::nlohmann_json allmin_warnings
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
# glibc's vector math library (libmvec): four sin, cos or exp per call in the AVX2 build
# (math/vector_math.cpp); without it the scalar libm calls are used.
if(ALLMIN_HAVE_X86_64_V3)
  find_library(ALLMIN_LIBMVEC mvec)
  if(ALLMIN_LIBMVEC)
    target_link_libraries(allmin_lib PRIVATE ${ALLMIN_LIBMVEC})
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
target_compile_definitions(allmin_lib PRIVATE
  ALLMIN_SOURCE_MODEL_DIR="${ALLMIN_SOURCE_MODEL_DIR}"
  ALLMIN_INSTALL_MODEL_DIR="${ALLMIN_INSTALL_MODEL_DIR}")
set_source_files_properties(viewer/viewer_page.cpp PROPERTIES
  COMPILE_DEFINITIONS ALLMIN_VIEWER_BUILD_DIR="${ALLMIN_VIEWER_BUILD_DIR}")

add_executable(allmin_cli cli/main.cpp cli/info.cpp cli/mtu.cpp cli/muscles.cpp cli/simulate.cpp
  cli/view.cpp cli/plot.cpp cli/export.cpp cli/validate.cpp)
set_target_properties(allmin_cli PROPERTIES OUTPUT_NAME allmin RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(allmin_cli PRIVATE allmin_lib CLI11::CLI11 nlohmann_json::nlohmann_json allmin_warnings)

install(TARGETS allmin_cli allmin_lib)
