configure_file(periporo/base/version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)

add_library(periporo_core SHARED
  periporo/base/error.cpp
  periporo/base/expression.cpp
  periporo/base/expression_derivative.cpp
  periporo/base/parameters.cpp
  periporo/base/registry.cpp
  periporo/base/schedule.cpp
  periporo/base/time_function.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/version.cpp"
  periporo/constitutive/elastic_moduli.cpp
  periporo/constitutive/material_point.cpp
  periporo/constitutive/loading_path.cpp
  periporo/constitutive/localization.cpp
  periporo/geometry/shape.cpp
  periporo/geometry/lattice.cpp
  periporo/geometry/random_field.cpp
  periporo/discretization/bond_families.cpp
  periporo/discretization/bond_integration.cpp
  periporo/discretization/pair_sub_families.cpp
  periporo/discretization/consistent_bond_weights.cpp
  periporo/mechanics/shape_tensor.cpp
  periporo/mechanics/bond_failure.cpp
  periporo/mechanics/deformation_gradient.cpp
  periporo/mechanics/force_state.cpp
  periporo/mechanics/point_correspondence.cpp
  periporo/mechanics/bond_deformation_gradient.cpp
  periporo/mechanics/sub_family_gradient.cpp
  periporo/mechanics/bond_associated_force.cpp
  periporo/mechanics/bond_associated_correspondence.cpp
  periporo/mechanics/stable_time_step.cpp
  periporo/simulation/constraint_layer.cpp
  periporo/simulation/initial_stress.cpp
  periporo/simulation/integration_points.cpp
  periporo/simulation/strength_variability.cpp
  periporo/simulation/model.cpp
  periporo/simulation/re_reference.cpp
  periporo/simulation/setup_context.cpp
  periporo/simulation/simulation.cpp
  periporo/simulation/stage.cpp
  periporo/simulation/step_snapshot.cpp
  periporo/scene/xml_document.cpp
  periporo/scene/scene_schema.cpp
  periporo/scene/scene_parameters.cpp
  periporo/scene/element_reader.cpp
  periporo/scene/scene_builder.cpp
  periporo/scene/material_point_file.cpp
  periporo/plugin/plugin_loader.cpp
  periporo/checkpoint/checkpoint.cpp
  periporo/checkpoint/global_layout.cpp
  periporo/distributed/communicator.cpp
  periporo/distributed/decomposition.cpp
  periporo/distributed/first_bad_point.cpp
)
add_library(periporo::core ALIAS periporo_core)
set_target_properties(periporo_core PROPERTIES OUTPUT_NAME periporo EXPORT_NAME core)
target_include_directories(periporo_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(periporo_core PUBLIC cxx_std_20)
target_link_libraries(periporo_core PUBLIC Eigen3::Eigen TBB::tbb PRIVATE pugixml::pugixml HDF5::HDF5 ${CMAKE_DL_LIBS})
target_compile_definitions(periporo_core PRIVATE
  PERIPORO_BUILD_PLUGIN_DIR="${PERIPORO_BUILD_PLUGIN_DIR}"
  PERIPORO_INSTALL_PLUGIN_DIR="${PERIPORO_PLUGIN_INSTALL_DIR}")
periporo_target_options(periporo_core)
# MPI stays private to the core: only distributed/communicator.cpp includes <mpi.h> (its C
# API: the deprecated C++ bindings are skipped).
if(PERIPORO_WITH_MPI)
  target_link_libraries(periporo_core PRIVATE MPI::MPI_C)
  set_source_files_properties(periporo/distributed/communicator.cpp PROPERTIES COMPILE_DEFINITIONS "PERIPORO_WITH_MPI;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
endif()
