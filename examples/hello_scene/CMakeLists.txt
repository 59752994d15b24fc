# A program of its own on the installed engine:
#   cmake -S examples/hello_scene -B hello -DCMAKE_PREFIX_PATH=<motorka's install prefix>
#   cmake --build hello && ./hello/hello_scene hello.png
cmake_minimum_required(VERSION 3.25)
project(hello_scene LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(motorka 0.1 REQUIRED)
add_executable(hello_scene hello_scene.cpp)
target_link_libraries(hello_scene PRIVATE motorka::engine)
