add_executable(motorka
  main.cpp
  render_command.cpp
  demo_command.cpp
  context_options.cpp
  options.cpp)
target_link_libraries(motorka PRIVATE motorka_render CLI11::CLI11 glfw motorka_warnings)
target_compile_definitions(motorka PRIVATE MOTORKA_VERSION="${PROJECT_VERSION}")
set_target_properties(motorka PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
