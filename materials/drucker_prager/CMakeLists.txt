periporo_add_plugin(drucker_prager drucker_prager.cpp drucker_prager_parameters.cpp return_map.cpp plugin.cpp)
target_include_directories(periporo_drucker_prager PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(periporo_drucker_prager PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PERIPORO_BUILD_PLUGIN_DIR})
periporo_target_options(periporo_drucker_prager)
# The vectorised plane-strain trial (plane_strain_trials.hpp) takes a square root and
# selects without branches. GCC vectorises it only when sqrt need not set errno and
# floating-point operations may be evaluated speculatively (no traps: the program never
# enables them). Neither option changes a computed value.
set_source_files_properties(drucker_prager.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
