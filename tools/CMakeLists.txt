add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE motorka_image CLI11::CLI11 motorka_warnings)
set_target_properties(imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
