find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # inflates the PNG writer's own deflate streams (cpu/run_deflate_test.cpp)
find_package(draco REQUIRED)  # the tests write Draco-compressed glTF files (support/draco_encode.hpp)
include(GoogleTest)
find_program(SPIRV_VAL spirv-val REQUIRED)

# Tests without a device: geometry, scene, camera, reference renderer.
add_executable(motorka_cpu_tests
  cpu/tessellation_test.cpp
  cpu/camera_test.cpp
  cpu/transform_test.cpp
  cpu/reference_test.cpp
  cpu/exact_reference_test.cpp
  cpu/options_test.cpp
  cpu/dnum_test.cpp
  cpu/surfaces_test.cpp
  cpu/luxo_test.cpp
  cpu/polygon_mesh_test.cpp
  cpu/wild_files_test.cpp
  cpu/metal_rough_test.cpp
  cpu/framing_test.cpp
  cpu/morph_test.cpp
  cpu/texture_test.cpp
  cpu/flip_test.cpp
  cpu/flip_stats_test.cpp
  cpu/adaptive_test.cpp
  cpu/gltf_test.cpp
  cpu/gltf_features_test.cpp
  cpu/gltf_animation_test.cpp
  cpu/error_map_colour_test.cpp
  cpu/vertex_reuse_test.cpp
  cpu/coarse_grids_test.cpp
  cpu/shadow_resolution_test.cpp
  cpu/scene_file_test.cpp
  cpu/shader_modules_test.cpp
  cpu/shadow_plan_test.cpp
  cpu/comparison_test.cpp
  cpu/plot_test.cpp
  cpu/run_deflate_test.cpp
  cpu/png_queue_test.cpp
  cpu/input_bounds_test.cpp
  cpu/budget_test.cpp
  ${PROJECT_SOURCE_DIR}/app/options.cpp)
target_compile_definitions(motorka_cpu_tests PRIVATE MOTORKA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(motorka_cpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motorka_cpu_tests PRIVATE motorka_scene motorka_budget motorka_reference motorka_image motorka_shaders motorka_render motorka_bench GTest::gtest_main draco::draco_static
                                                ZLIB::ZLIB motorka_warnings)
gtest_discover_tests(motorka_cpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# Device tests: lavapipe with the validation layer on; any validation message fails the test.
add_executable(motorka_gpu_tests
  support/gpu_fixture.cpp
  support/reference_check.cpp
  gpu/slice_render_test.cpp
  gpu/luxo_render_test.cpp
  gpu/flag_test.cpp
  gpu/visibility_test.cpp
  gpu/split_view_test.cpp
  gpu/shadow_test.cpp
  gpu/numerics_test.cpp
  gpu/convergence_test.cpp
  gpu/backend_test.cpp
  gpu/scene_file_render_test.cpp
  gpu/gltf_render_test.cpp
  gpu/gltf_features_render_test.cpp
  gpu/as_authored_render_test.cpp
  gpu/error_map_test.cpp
  gpu/ground_truth_test.cpp
  gpu/view_culling_test.cpp
  gpu/instancing_test.cpp
  gpu/budget_render_test.cpp)
target_include_directories(motorka_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motorka_gpu_tests PRIVATE MOTORKA_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references"
                                                    MOTORKA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(motorka_gpu_tests PRIVATE motorka_render motorka_reference motorka_budget GTest::gtest_main motorka_warnings draco::draco_static)
# In the sanitizer build LeakSanitizer runs on the device tests too. The Vulkan loader unloads the
# driver and the validation layer before the leak check, which leaves their allocations as
# '<unknown module>' that no suppression can name; preloading both keeps them mapped, so that
# tests/lsan.supp suppresses them by library and what remains is motorka's (leak_probe shows it).
set(MOTORKA_DEVICE_TEST_ENVIRONMENT "")
set(MOTORKA_SHELL_TEST_ENVIRONMENT "")
if(MOTORKA_SANITIZE)
  find_library(MOTORKA_LAVAPIPE_LIBRARY vulkan_lvp REQUIRED)
  find_library(MOTORKA_VALIDATION_LIBRARY VkLayer_khronos_validation REQUIRED)
  # The sanitizer runtime first, as it must be; tools/test.sh sets ASAN_OPTIONS and LSAN_OPTIONS.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE MOTORKA_ASAN_RUNTIME
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MOTORKA_DEVICE_PRELOAD "${MOTORKA_ASAN_RUNTIME}:${MOTORKA_LAVAPIPE_LIBRARY}:${MOTORKA_VALIDATION_LIBRARY}")
  set(MOTORKA_DEVICE_TEST_ENVIRONMENT "LD_PRELOAD=${MOTORKA_DEVICE_PRELOAD}")
  # The shell tests run motorka without the leak check: preloading the driver there would load it
  # into Xvfb and the window manager too.
  # MOTORKA_SANITIZED: the demo soak's memory bound is the Release build's (ASan's allocator keeps
  # freed memory in quarantine and its stack depot, so resident memory says nothing there).
  set(MOTORKA_SHELL_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "MOTORKA_SANITIZED=1")
endif()
gtest_discover_tests(motorka_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu ENVIRONMENT "${MOTORKA_DEVICE_TEST_ENVIRONMENT}")
if(MOTORKA_SANITIZE)
  # A deliberate leak in device code that LeakSanitizer must report.
  add_executable(leak_probe support/leak_probe.cpp)
  target_link_libraries(leak_probe PRIVATE motorka_render motorka_warnings)
  add_test(NAME lsan_sees_device_code_leaks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lsan_probe_test.sh $<TARGET_FILE:leak_probe>)
  set_tests_properties(lsan_sees_device_code_leaks PROPERTIES LABELS gpu ENVIRONMENT "${MOTORKA_DEVICE_TEST_ENVIRONMENT}")
endif()

# Every SPIR-V module we ship passes spirv-val.
add_test(NAME spirv_val_all_modules
  COMMAND ${CMAKE_COMMAND} -DSPIRV_VAL=${SPIRV_VAL}
          -DLIST=${PROJECT_BINARY_DIR}/shaders_glsl/motorka_shaders_modules.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/spirv_val.cmake)

# docs/scene.schema.json agrees with the loader on scenes/, docs/scenes.md and bad files.
find_program(PYTHON3 python3 REQUIRED)
# The browser and scipy tests need Debian's python3-selenium and python3-scipy. A python3 ahead of
# Debian's on the PATH (a virtual environment, pyenv) may lack them; then Debian's is used, and
# without either the tests say what is missing.
set(MOTORKA_TEST_PYTHON ${PYTHON3})
execute_process(COMMAND ${PYTHON3} -c "import selenium, scipy" RESULT_VARIABLE motorka_python_lacks OUTPUT_QUIET ERROR_QUIET)
if(motorka_python_lacks)
  find_program(MOTORKA_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(MOTORKA_DEBIAN_PYTHON3)
    set(MOTORKA_TEST_PYTHON ${MOTORKA_DEBIAN_PYTHON3})
  endif()
endif()
# When Vulkan fails: the fault layer, the sweeps over every fallible call, memory exhaustion,
# concurrent renders (faults.cmake).
include(faults.cmake)

add_test(NAME scene_schema COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scene_schema_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(scene_schema PROPERTIES LABELS cpu)

# The size limits and a repository that stands alone (docs/architecture.md, "House rules").
add_test(NAME house_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/house_rules_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(house_rules PROPERTIES LABELS cpu)

# Every command that README.md and docs/ show, run as the page shows it (its header says what it
# bounds and what it leaves out). Once, in the Release build: the commands are the same under the
# sanitizers, which the other tests run them under, and the pages' figures are Release's.
if(NOT MOTORKA_SANITIZE)
  add_test(NAME docs_commands COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands_test.py $<TARGET_FILE:motorka> ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_commands PROPERTIES LABELS gpu TIMEOUT 1200)
endif()

# bench --compare's U test and ratio interval against scipy's on synthetic runs.
add_test(NAME compare_against_scipy COMMAND ${MOTORKA_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_stats_test.py $<TARGET_FILE:motorka>)
set_tests_properties(compare_against_scipy PROPERTIES LABELS cpu ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The benchmark's index.html in headless Chromium (Selenium): points, tooltips, images, sorting.
add_test(NAME report_in_a_browser COMMAND ${MOTORKA_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py $<TARGET_FILE:motorka>)
set_tests_properties(report_in_a_browser PROPERTIES LABELS gpu TIMEOUT 900 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# check's index.html in headless Chromium: failures first, the golden/new toggle, the filter.
add_test(NAME check_report_in_a_browser COMMAND ${MOTORKA_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_browser_test.py $<TARGET_FILE:motorka> ${PROJECT_SOURCE_DIR})
set_tests_properties(check_report_in_a_browser PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The manual page lists every subcommand and option.
add_test(NAME man_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.sh $<TARGET_FILE:motorka> ${MOTORKA_MAN_PAGE})
set_tests_properties(man_page PROPERTIES LABELS cpu)

# The command line as a user meets it.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(cli PROPERTIES LABELS gpu ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# render --max-flip on every bundled scene, the scene file's budget, sequences, its errors.
add_test(NAME budget_cli COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/budget_cli_test.py $<TARGET_FILE:motorka> ${PROJECT_SOURCE_DIR})
set_tests_properties(budget_cli PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# compare and check on a copy of examples/frame_tests: passing, failing cases, --update, a missing
# golden, sizes, junit.xml, shards merged, bad suites.
add_test(NAME check_suite COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_test.py $<TARGET_FILE:motorka> ${PROJECT_SOURCE_DIR})
set_tests_properties(check_suite PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The Python module (-DMOTORKA_PYTHON=ON): pytest against the command line, and the notebook run
# top to bottom, with the module of this build on PYTHONPATH and Debian's interpreter.
if(MOTORKA_PYTHON)
  set(MOTORKA_PYTHON_TEST_ENVIRONMENT PYTHONPATH=${PROJECT_BINARY_DIR}/python MOTORKA=$<TARGET_FILE:motorka>
      MOTORKA_SOURCE_DIR=${PROJECT_SOURCE_DIR} PYDEVD_DISABLE_FILE_VALIDATION=1)
  add_test(NAME python_module COMMAND ${MOTORKA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_motorka.py)
  set_tests_properties(python_module PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_PYTHON_TEST_ENVIRONMENT};MOTORKA_VALIDATION=1")
  add_test(NAME python_notebook COMMAND ${MOTORKA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/notebook_test.py
           ${PROJECT_SOURCE_DIR}/docs/notebooks/trade.ipynb)
  set_tests_properties(python_notebook PROPERTIES LABELS gpu TIMEOUT 900 ENVIRONMENT "${MOTORKA_PYTHON_TEST_ENVIRONMENT};MOTORKA_VALIDATION=1")
endif()

# Output targets: links, FIFOs, devices, '-', write errors, signals, concurrent writers.
add_test(NAME output_targets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(output_targets PROPERTIES LABELS gpu TIMEOUT 300 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# Files from strangers: the hostile corpus (tests/hostile), each case one line and exit 1 within 2 s
# and 512 MB, refused before the device is made (in both builds).
add_test(NAME hostile_files COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_files_test.py $<TARGET_FILE:motorka>)
set_tests_properties(hostile_files PROPERTIES LABELS cpu ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The installed engine: find_package(motorka) and pkg-config, examples/hello_scene against it. Not
# in the sanitizer build: a program built without the sanitizers cannot link its libraries.
if(NOT MOTORKA_SANITIZE)
  add_test(NAME install_and_example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
           $<TARGET_FILE:motorka> $<TARGET_FILE:imgdiff> ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_and_example PROPERTIES LABELS gpu TIMEOUT 300 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")
endif()

# The demo's overlay, split view and error map under Xvfb.
add_test(NAME overlay_split_error_map COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/overlay_test.sh $<TARGET_FILE:motorka> $<TARGET_FILE:imgdiff>)
set_tests_properties(overlay_split_error_map PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# Sharding: render --frames and bench in three shards through GNU parallel, bench --merge.
add_test(NAME shards_through_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(shards_through_parallel PROPERTIES LABELS gpu TIMEOUT 600 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The windowed demo under Xvfb, against the headless renderer.
add_test(NAME demo_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh $<TARGET_FILE:motorka> $<TARGET_FILE:imgdiff>)
set_tests_properties(demo_xvfb PROPERTIES LABELS gpu TIMEOUT 900 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The soak test runs on its own (it takes about a minute).
add_executable(motorka_soak_test support/gpu_fixture.cpp gpu/soak_test.cpp)
target_include_directories(motorka_soak_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motorka_soak_test PRIVATE MOTORKA_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references")
target_link_libraries(motorka_soak_test PRIVATE motorka_render GTest::gtest_main motorka_warnings)
add_test(NAME soak_10000_frames COMMAND motorka_soak_test)
set_tests_properties(soak_10000_frames PROPERTIES LABELS "gpu;soak" TIMEOUT 900 ENVIRONMENT "${MOTORKA_DEVICE_TEST_ENVIRONMENT}")

# The benchmark's quick smoke run and the peer workload.
add_test(NAME bench_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:motorka>)
# Alone: its --compare check times frames, which a test beside it on the same cores would slow.
set_tests_properties(bench_quick PROPERTIES LABELS gpu TIMEOUT 300 RUN_SERIAL TRUE ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")

# The longest tests start first, so that on a fresh clone (no timings recorded yet) ctest -j does
# not leave one of them running alone at the end. Costs: seconds in the sanitizer build on 2 cores.
set_tests_properties(demo_xvfb PROPERTIES COST 180)
set_tests_properties(bench_quick PROPERTIES COST 75)
set_tests_properties(cli PROPERTIES COST 50)
set_tests_properties(soak_10000_frames PROPERTIES COST 42)
set_tests_properties(output_targets shards_through_parallel overlay_split_error_map PROPERTIES COST 28)
if(NOT MOTORKA_SANITIZE)
  set_tests_properties(install_and_example PROPERTIES COST 30)
endif()
