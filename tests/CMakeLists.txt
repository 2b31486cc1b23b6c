find_package(Catch2 REQUIRED)
include(Catch)

add_library(periporo_test_support STATIC support/scene_fixture.cpp support/catch_main.cpp)
target_include_directories(periporo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR})
# periporo_modules is linked into each test program directly (not through this static
# library), so that every module object and its registration is kept.
target_link_libraries(periporo_test_support PUBLIC periporo_core Catch2::Catch2)
target_include_directories(periporo_test_support PUBLIC $<TARGET_PROPERTY:periporo_modules,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(periporo_test_support PUBLIC
  PERIPORO_TEST_PLUGIN_DIR="${PERIPORO_BUILD_PLUGIN_DIR}"
  PERIPORO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
periporo_target_options(periporo_test_support)
# GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s std::function, reached
# through Catch2's main (std::regex); not our code, and GCC 13 no longer warns.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(support/catch_main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()

# A plugin with a wrong ABI version, for the loader's refusal test.
add_library(periporo_wrong_abi MODULE support/wrong_abi_plugin.cpp)
set_target_properties(periporo_wrong_abi PROPERTIES PREFIX "lib" OUTPUT_NAME "periporo_wrong_abi"
                      LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-plugins")
target_compile_definitions(periporo_test_support PUBLIC PERIPORO_TEST_WRONG_ABI_DIR="${PROJECT_BINARY_DIR}/test-plugins")
# A plugin with a boundary condition of its own, for the distributed runs' test.
periporo_add_plugin(foundation support/foundation_plugin.cpp)
periporo_target_options(periporo_foundation)
set_target_properties(periporo_foundation PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-plugins")

# One executable per test folder; every TEST_CASE becomes a ctest test with the folder
# as its label (ctest -L unit, -L verification, -L regression).
function(periporo_test_suite label)
  add_executable(test_${label} ${ARGN})
  target_link_libraries(test_${label} PRIVATE periporo_test_support periporo_modules)
  add_dependencies(test_${label} periporo_elastic periporo_drucker_prager periporo_pore_fluid periporo_wrong_abi periporo_foundation)
  periporo_target_options(test_${label})
  # A filter that matches no test case (a name with ";" is split by CTest) must fail:
  # Catch2 v2 exits 0 after "No tests ran".
  catch_discover_tests(test_${label} TEST_PREFIX "${label}: "
                       PROPERTIES LABELS ${label} FAIL_REGULAR_EXPRESSION "No tests ran")
endfunction()

periporo_test_suite(unit
  unit/test_parameters.cpp
  unit/test_neighbor_search.cpp
  unit/test_time_function.cpp
  unit/test_plugins.cpp
  unit/test_geometry.cpp
  unit/test_surface_loads.cpp
  unit/test_hencky.cpp
  unit/test_scene_parameters.cpp
  unit/test_expression.cpp
  unit/test_landslide_measures.cpp
  unit/test_global_layout.cpp
  unit/test_decomposition.cpp
  unit/test_random_field.cpp
  unit/test_vectorizable_log.cpp)
periporo_test_suite(verification
  verification/test_affine_patch.cpp
  verification/test_pore_fluid.cpp
  verification/test_mirror_faces.cpp
  verification/test_pore_fluid_on_bonds.cpp
  verification/test_point_fields.cpp
  verification/test_initial_stress.cpp
  verification/test_expression_fields.cpp
  verification/test_constraint_layer.cpp
  verification/test_zero_energy_growth.cpp
  verification/test_energy_ledger.cpp
  verification/test_bond_associated.cpp
  verification/test_sub_family_gradient.cpp
  verification/test_consistent_bond_weights.cpp
  verification/test_quadratic_patch.cpp
  verification/test_rigid_rotation.cpp
  verification/test_wave_speed.cpp
  verification/test_drucker_prager.cpp
  verification/test_affine_plasticity.cpp
  verification/test_second_order_work.cpp
  verification/test_verification_problems.cpp
  verification/test_friction.cpp
  verification/test_re_reference.cpp
  verification/test_bond_failure.cpp
  verification/test_stages_events.cpp
  verification/test_point_removal.cpp
  verification/test_strength_variability.cpp
  verification/test_contact.cpp
  verification/test_split_stabilization.cpp
  verification/test_localization.cpp)
target_link_libraries(test_verification PRIVATE periporo_verification)
periporo_test_suite(regression
  regression/test_determinism.cpp
  regression/test_last_good_state.cpp
  regression/test_bad_input.cpp
  regression/test_checkpoint_damage.cpp
  regression/test_shear_bands.cpp
  regression/test_sainte_monique.cpp)

add_subdirectory(cli)

# The measures of the analysis scripts (scripts/, Python 3 with numpy, which
# scripts/install-dependencies.sh installs) on synthetic fields with known answers. The
# system interpreter first: a user's own Python on the PATH may lack numpy.
find_program(PERIPORO_PYTHON3 python3 HINTS /usr/bin REQUIRED)
add_test(NAME "scripts: slope_localisation.py finds the dips of known shear bands"
         COMMAND ${PERIPORO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_slope_localisation.py)
set_tests_properties("scripts: slope_localisation.py finds the dips of known shear bands" PROPERTIES LABELS scripts)
# The shipped Sainte-Monique scene's layer localises, and with the bond's own volume it
# does not (two coarse runs of 12 s, one thread each, side by side: about 15 s).
add_test(NAME "regression: Sainte-Monique, coarse: the layer breaks along bands, and with the bond's own volume it thins uniformly"
         COMMAND ${PERIPORO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_sainte_monique_localisation.py
                 $<TARGET_FILE:periporo> ${PROJECT_SOURCE_DIR})
set_tests_properties("regression: Sainte-Monique, coarse: the layer breaks along bands, and with the bond's own volume it thins uniformly"
                     PROPERTIES LABELS regression PROCESSORS 2)
add_test(NAME "scripts: retrogression_stages.py counts the stages of a known scarp history"
         COMMAND ${PERIPORO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_retrogression_stages.py)
set_tests_properties("scripts: retrogression_stages.py counts the stages of a known scarp history"
                     PROPERTIES LABELS scripts)
