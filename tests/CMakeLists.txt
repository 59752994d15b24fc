find_package(GTest REQUIRED)
include(GoogleTest)
find_program(SPIRV_VAL spirv-val REQUIRED)

# Tests without a device: geometry, scene, camera, reference renderer.
add_executable(motorka_cpu_tests
  cpu/tessellation_test.cpp
  cpu/camera_test.cpp
  cpu/transform_test.cpp
  cpu/reference_test.cpp
  cpu/options_test.cpp
  cpu/dnum_test.cpp
  cpu/surfaces_test.cpp
  cpu/luxo_test.cpp
  cpu/polygon_mesh_test.cpp
  cpu/texture_test.cpp
  cpu/flip_test.cpp
  cpu/adaptive_test.cpp
  cpu/vertex_reuse_test.cpp
  cpu/shadow_resolution_test.cpp
  cpu/scene_file_test.cpp
  ${PROJECT_SOURCE_DIR}/app/options.cpp)
target_compile_definitions(motorka_cpu_tests PRIVATE MOTORKA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(motorka_cpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(motorka_cpu_tests PRIVATE motorka_scene motorka_reference motorka_image GTest::gtest_main motorka_warnings)
gtest_discover_tests(motorka_cpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# Device tests: lavapipe with the validation layer on; any validation message fails the test.
add_executable(motorka_gpu_tests
  support/gpu_fixture.cpp
  support/reference_check.cpp
  gpu/slice_render_test.cpp
  gpu/luxo_render_test.cpp
  gpu/flag_test.cpp
  gpu/visibility_test.cpp
  gpu/shadow_test.cpp
  gpu/numerics_test.cpp
  gpu/convergence_test.cpp
  gpu/backend_test.cpp
  gpu/scene_file_render_test.cpp)
target_include_directories(motorka_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motorka_gpu_tests PRIVATE MOTORKA_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references"
                                                    MOTORKA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(motorka_gpu_tests PRIVATE motorka_render motorka_reference GTest::gtest_main motorka_warnings)
gtest_discover_tests(motorka_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)

# Every SPIR-V module we ship passes spirv-val.
add_test(NAME spirv_val_all_modules
  COMMAND ${CMAKE_COMMAND} -DSPIRV_VAL=${SPIRV_VAL}
          -DLIST=${PROJECT_BINARY_DIR}/shaders_glsl/motorka_shaders_modules.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/spirv_val.cmake)

# docs/scene.schema.json agrees with the loader on scenes/, docs/scenes.md and bad files.
find_program(PYTHON3 python3 REQUIRED)
add_test(NAME scene_schema COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scene_schema_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(scene_schema PROPERTIES LABELS cpu)

# The command line as a user meets it.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(cli PROPERTIES LABELS gpu)

# Output targets: links, FIFOs, devices, '-', write errors, signals, concurrent writers.
add_test(NAME output_targets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(output_targets PROPERTIES LABELS gpu TIMEOUT 300)

# The windowed demo under Xvfb, against the headless renderer.
add_test(NAME demo_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh $<TARGET_FILE:motorka> $<TARGET_FILE:imgdiff>)
set_tests_properties(demo_xvfb PROPERTIES LABELS gpu TIMEOUT 300)

# The soak test runs on its own (it takes about a minute).
add_executable(motorka_soak_test support/gpu_fixture.cpp gpu/soak_test.cpp)
target_include_directories(motorka_soak_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motorka_soak_test PRIVATE MOTORKA_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references")
target_link_libraries(motorka_soak_test PRIVATE motorka_render GTest::gtest_main motorka_warnings)
add_test(NAME soak_10000_frames COMMAND motorka_soak_test)
set_tests_properties(soak_10000_frames PROPERTIES LABELS "gpu;soak" TIMEOUT 900)

# The benchmark's quick smoke run and the peer workload.
add_test(NAME bench_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(bench_quick PROPERTIES LABELS gpu TIMEOUT 300)
