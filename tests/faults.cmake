add_subdirectory(support/fault_layer)
# The fault layer fails the call it is asked to and no other (a tiny program, counted by hand).
add_test(NAME fault_layer COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fault_layer_test.py $<TARGET_FILE:fault_probe>
                                  ${MOTORKA_FAULT_LAYER_DIR} "${MOTORKA_DEVICE_PRELOAD}")
set_tests_properties(fault_layer PROPERTIES LABELS gpu TIMEOUT 300)
# examples/hello_scene built in the tree (as the install test builds it against the installed
# engine), for the library's fault sweep; in the sanitizer build too, for the leak check.
add_executable(hello_scene_in_tree ${PROJECT_SOURCE_DIR}/examples/hello_scene/hello_scene.cpp)
target_link_libraries(hello_scene_in_tree PRIVATE motorka_engine)
target_include_directories(hello_scene_in_tree PRIVATE ${PROJECT_SOURCE_DIR}/engine)
# Memory exhaustion outside Vulkan under ulimit -v (not in the sanitizer build: ASan's shadow memory
# needs terabytes of address space).
if(NOT MOTORKA_SANITIZE)
  add_test(NAME out_of_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_memory_test.sh $<TARGET_FILE:motorka> ${MOTORKA_TEST_PYTHON})
  set_tests_properties(out_of_memory PROPERTIES LABELS gpu TIMEOUT 300)
endif()

# Every fallible Vulkan call of each run failed once with every error vk.xml allows it
# (fault_sweep_test.py). The stride fails every S-th (call, error) pair, to keep the sweeps within
# about 4 minutes of the sanitizer build on 2 cores; MOTORKA_FAULT_STRIDE=1 runs them whole. In the
# sanitizer build the runs get the device tests' preload, so LeakSanitizer checks them too.
set(motorka_sweeps render_map:12:0 render_planar:30:5 frames:12:3 bench:12:1 error_map:30:7 hello_scene:16:2 demo:10:0)
foreach(sweep ${motorka_sweeps})
  string(REPLACE ":" ";" parts ${sweep})
  list(GET parts 0 run)
  list(GET parts 1 stride)
  list(GET parts 2 offset)
  set(program $<TARGET_FILE:motorka>)
  if(run STREQUAL "hello_scene")
    set(program $<TARGET_FILE:hello_scene_in_tree>)
  endif()
  add_test(NAME fault_sweep_${run}
           COMMAND ${MOTORKA_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fault_sweep_test.py ${run} --motorka ${program}
                   --layer-dir ${MOTORKA_FAULT_LAYER_DIR} --stride ${stride} --offset ${offset} --jobs 2
                   --preload "${MOTORKA_DEVICE_PRELOAD}")
  # Alone, on both cores: the runs would slow the timed tests beside them, and these beside them.
  set_tests_properties(fault_sweep_${run} PROPERTIES LABELS gpu TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()

# Eight render --frames processes at once into one folder, disjoint and overlapping.
add_test(NAME concurrent_frames COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_frames_test.sh $<TARGET_FILE:motorka>)
set_tests_properties(concurrent_frames PROPERTIES LABELS gpu TIMEOUT 300 ENVIRONMENT "${MOTORKA_SHELL_TEST_ENVIRONMENT}")
