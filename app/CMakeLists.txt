add_executable(motorka
  main.cpp
  render_command.cpp
  demo_command.cpp
  demo_scenario.cpp
  demo_hud.cpp
  demo_views.cpp
  context_options.cpp
  bench_command.cpp
  bench_sweep.cpp
  bench_engine_costs.cpp
  bench_reports.cpp
  bench_peer.cpp
  bench_merge.cpp
  options.cpp
  scene_source.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(motorka PRIVATE motorka_present motorka_render motorka_reference motorka_bench CLI11::CLI11 glfw
                      nlohmann_json::nlohmann_json motorka_warnings)
target_compile_definitions(motorka PRIVATE MOTORKA_VERSION="${PROJECT_VERSION}")
set_target_properties(motorka PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
