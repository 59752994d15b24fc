# libFuzzer targets (clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DMOTORKA_FUZZ=ON).
foreach(target fuzz_obj fuzz_text fuzz_scene fuzz_texture fuzz_gltf)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_obj PRIVATE motorka_geometry)
target_sources(fuzz_text PRIVATE ${PROJECT_SOURCE_DIR}/app/options.cpp ${PROJECT_SOURCE_DIR}/engine/scene/work_budget.cpp)
target_include_directories(fuzz_text PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(fuzz_text PRIVATE glm::glm)
# The scene reader's own sources, compiled into the target so that they are instrumented too.
target_sources(fuzz_scene PRIVATE ${MOTORKA_SCENE_READER_SOURCES})
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/engine)
find_package(nlohmann_json REQUIRED)
target_link_libraries(fuzz_scene PRIVATE glm::glm nlohmann_json::nlohmann_json motorka_image)
target_link_libraries(fuzz_texture PRIVATE motorka_image)
# glTF: the loader and tinygltf's implementation are in motorka_scene, instrumented like the rest.
target_link_libraries(fuzz_gltf PRIVATE motorka_scene)
