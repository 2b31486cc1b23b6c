include(${PROJECT_SOURCE_DIR}/cmake/PeriporoPlugin.cmake)
add_subdirectory(elastic)
add_subdirectory(drucker_prager)
