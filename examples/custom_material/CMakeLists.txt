# An out-of-tree periporo material, built against the installed package:
#   cmake -S examples/custom_material -B build-neo -DCMAKE_PREFIX_PATH=<periporo prefix>
#   cmake --build build-neo
#   PERIPORO_PLUGIN_PATH=build-neo periporo run examples/custom_material/neo_hookean_block.xml
cmake_minimum_required(VERSION 3.20)
project(periporo_neo_hookean LANGUAGES CXX)

find_package(periporo 0.1 REQUIRED)

# Builds libperiporo_neo_hookean.so, loaded by scenes with <plugin name="neo_hookean"/>.
periporo_add_plugin(neo_hookean neo_hookean.cpp)
