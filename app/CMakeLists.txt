# What the commands do, apart from the demo's window: a library of its own, so that the Python
# module (app/python) draws its frames through the very code that `render` does.
add_library(motorka_cli STATIC
  render_command.cpp
  render_setup.cpp
  compare_command.cpp
  check_command.cpp
  check_suite.cpp
  check_run.cpp
  check_report.cpp
  check_html.cpp
  html_text.cpp
  render_budget.cpp
  input_limits.cpp
  progress_line.cpp
  context_options.cpp
  bench_command.cpp
  bench_sweep.cpp
  bench_budget.cpp
  bench_engine_costs.cpp
  bench_reports.cpp
  bench_peer.cpp
  bench_scaling.cpp
  process_memory.cpp
  bench_merge.cpp
  bench_compare.cpp
  bench_plots.cpp
  bench_html.cpp
  options.cpp
  scene_source.cpp)
find_package(nlohmann_json REQUIRED)
target_include_directories(motorka_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motorka_cli PUBLIC motorka_render motorka_reference motorka_budget motorka_bench CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE motorka_warnings)
target_compile_definitions(motorka_cli PRIVATE MOTORKA_VERSION="${PROJECT_VERSION}")

add_executable(motorka
  main.cpp
  demo_command.cpp
  demo_session.cpp
  demo_input.cpp
  demo_scenario.cpp
  demo_hud.cpp
  demo_views.cpp
  demo_budget.cpp)
target_link_libraries(motorka PRIVATE motorka_cli motorka_present glfw motorka_warnings)
target_compile_definitions(motorka PRIVATE MOTORKA_VERSION="${PROJECT_VERSION}")
set_target_properties(motorka PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The manual page, `man motorka`, written from the commands' --help by help2man (Debian's package).
if(NOT MOTORKA_FUZZ)
  find_program(MOTORKA_HELP2MAN help2man REQUIRED)
  set(MOTORKA_MAN_PAGE ${PROJECT_BINARY_DIR}/motorka.1 CACHE INTERNAL "")
  add_custom_command(OUTPUT ${MOTORKA_MAN_PAGE}
                     COMMAND ${CMAKE_COMMAND} -DMOTORKA=$<TARGET_FILE:motorka> -DHELP2MAN=${MOTORKA_HELP2MAN}
                             -DOUT=${MOTORKA_MAN_PAGE} -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
                     DEPENDS motorka ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
                     COMMENT "Writing the manual page motorka.1 (help2man)")
  add_custom_target(motorka_man_page ALL DEPENDS ${MOTORKA_MAN_PAGE})
  include(GNUInstallDirs)
  install(TARGETS motorka RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${MOTORKA_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

if(MOTORKA_PYTHON)
  add_subdirectory(python)
endif()
