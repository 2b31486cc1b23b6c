cmake_minimum_required(VERSION 3.20)
project(periporo VERSION 0.1.0 DESCRIPTION "Large-deformation elastoplastic periporomechanics"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PERIPORO_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(PERIPORO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PERIPORO_BUILD_TESTS "Build the Catch2 tests" ON)
option(PERIPORO_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(PERIPORO_FUZZ "Build the libFuzzer target tests/fuzz (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
set(PERIPORO_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/periporo")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(PERIPORO_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/lib/periporo")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(pugixml REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)

include(cmake/PeriporoCompileOptions.cmake)

add_subdirectory(framework)
add_subdirectory(modules)
add_subdirectory(materials)
add_subdirectory(apps)

if(PERIPORO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PERIPORO_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(PERIPORO_BUILD_BENCHMARKS OR PERIPORO_BUILD_TESTS)  # the tests use the verification problems
  add_subdirectory(benchmarks)
endif()

include(cmake/PeriporoInstall.cmake)
