# periporo_add_plugin(NAME sources...): builds libperiporo_NAME.so, a run-time loaded
# plugin, against periporo::core (installed) or periporo_core (in the source tree).
function(periporo_add_plugin name)
  set(target periporo_${name})
  add_library(${target} MODULE ${ARGN})
  if(TARGET periporo::core)
    target_link_libraries(${target} PRIVATE periporo::core)
  else()
    target_link_libraries(${target} PRIVATE periporo_core)
  endif()
  target_compile_features(${target} PRIVATE cxx_std_20)
  set_target_properties(${target} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
endfunction()
