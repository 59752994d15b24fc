cmake_minimum_required(VERSION 3.25)
project(motorka VERSION 0.1.0 DESCRIPTION "A small, exact Vulkan 3D engine" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(TINYOBJ REQUIRED IMPORTED_TARGET tinyobjloader)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Our own code builds warning-free; third-party headers come in as SYSTEM includes.
add_library(motorka_warnings INTERFACE)
# -Wno-missing-field-initializers: `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` zero-fills the rest on purpose.
target_compile_options(motorka_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wno-missing-field-initializers)

include(MotorkaShaders)

# An AddressSanitizer + UndefinedBehaviorSanitizer build of everything (tools/test.sh runs the
# whole suite in one), and the libFuzzer targets (clang).
option(MOTORKA_SANITIZE "Build with ASan and UBSan" OFF)
option(MOTORKA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(MOTORKA_SANITIZE OR MOTORKA_FUZZ)
  # Line tables only (-g1): the sanitizers' stack traces keep file and line, and the build does not
  # write full debug information for every template of json, glm and GoogleTest.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOTORKA_SANITIZE)
  # -O1 (after the build type's -O2, so it wins): the instrumented build compiles in about 60% of
  # the time at -O2 (tests/cpu/gltf_test.cpp: 34 s against 68 s), and its tests spend their time
  # in lavapipe, which is not instrumented. The fuzz build keeps -O2 (inputs per second matter).
  # GCC's -Wmaybe-uninitialized gives false positives inside libstdc++'s <regex> at -O1 with ASan;
  # the Release build keeps the warning.
  add_compile_options(-O1 -Wno-maybe-uninitialized)
endif()
if(MOTORKA_FUZZ)
  # Every library a fuzz target links is instrumented for coverage, so libFuzzer sees the code
  # under test and not only the target's own few lines (the targets add -fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (app/python, docs/python.md) is a shared library that links the engine's
# static libraries, so they are built position-independent when it is on.
option(MOTORKA_PYTHON "Build the Python module (pybind11, NumPy)" OFF)
if(MOTORKA_PYTHON)
  if(MOTORKA_SANITIZE OR MOTORKA_FUZZ)
    message(FATAL_ERROR "MOTORKA_PYTHON is for the Release build: an instrumented module needs the sanitizers' runtime preloaded into Python")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(shaders_glsl)
add_subdirectory(engine)
add_subdirectory(app)
add_subdirectory(tools)

if(MOTORKA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

option(MOTORKA_BUILD_TESTS "Build the test suite" ON)
if(MOTORKA_BUILD_TESTS AND NOT MOTORKA_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
