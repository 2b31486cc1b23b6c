add_executable(periporo
  periporo/main.cpp
  periporo/run_command.cpp
  periporo/list_command.cpp
  periporo/drive_command.cpp
  periporo/progress_line.cpp
  periporo/output_folder.cpp
)
target_include_directories(periporo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(periporo PRIVATE periporo_core periporo_modules)
add_dependencies(periporo periporo_elastic periporo_drucker_prager)
periporo_target_options(periporo)
