# libFuzzer target (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DPERIPORO_FUZZ=ON
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE periporo_core periporo_modules)
target_compile_definitions(fuzz_scene PRIVATE PERIPORO_FUZZ_PLUGIN_DIR="${PERIPORO_BUILD_PLUGIN_DIR}")
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
add_dependencies(fuzz_scene periporo_elastic periporo_drucker_prager)
periporo_target_options(fuzz_scene)

# The committed seed corpus, run once (no mutation) as a test.
add_test(NAME "fuzz: scene parser on its seed corpus"
         COMMAND fuzz_scene -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties("fuzz: scene parser on its seed corpus" PROPERTIES LABELS fuzz)
