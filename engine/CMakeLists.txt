# One library per layer; dependencies point one way (docs/architecture.md). Only gpu and render
# see Vulkan. Installed (cmake --install), the headers live in include/motorka and the libraries
# are motorka::<layer> (install.cmake).
set(MOTORKA_ENGINE_INCLUDES $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/motorka>)
set(MOTORKA_WARNINGS $<BUILD_INTERFACE:motorka_warnings>)
add_library(motorka_geometry STATIC
  geometry/mesh_data.cpp
  geometry/param_surface.cpp
  geometry/surfaces.cpp
  geometry/box.cpp
  geometry/geometry.cpp
  geometry/polygon_mesh.cpp
  geometry/tangents.cpp
  geometry/vertex_reuse.cpp
  geometry/coarse_grids.cpp)
target_include_directories(motorka_geometry PUBLIC ${MOTORKA_ENGINE_INCLUDES})
find_package(meshoptimizer REQUIRED)
target_link_libraries(motorka_geometry PUBLIC glm::glm PRIVATE meshoptimizer::meshoptimizer ${MOTORKA_WARNINGS})
if(MOTORKA_FUZZ)
  target_sources(motorka_geometry PRIVATE geometry/tinyobj_implementation.cpp)
else()
  target_link_libraries(motorka_geometry PRIVATE PkgConfig::TINYOBJ)
endif()

# Scene files (docs/scenes.md): reading with positions, writing, building a Scene. The fuzz build
# compiles the same list into its target, instrumented.
set(MOTORKA_SCENE_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/located_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/json_depth.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/scene_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/scene_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/scene_names.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/animation.cpp
  CACHE INTERNAL "")
# Model files as scenes: glTF (scene_file/gltf_loader.hpp; tinygltf's implementation compiled from
# Debian's header) and OBJ (obj_scene.hpp), with the view they get when they bring none.
set(MOTORKA_GLTF_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_accessors.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_materials.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_primitive.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_draco.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_animation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_json_edit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/gltf_meshopt.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/obj_scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/default_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_file/tinygltf_implementation.cpp
  CACHE INTERNAL "")
# The built-in LuxoGrandpa and gallery are scenes/luxo.json and gallery.json, compiled in (configure_file re-runs when it changes).
file(READ ${PROJECT_SOURCE_DIR}/scenes/luxo.json MOTORKA_LUXO_JSON)
file(READ ${PROJECT_SOURCE_DIR}/scenes/gallery.json MOTORKA_GALLERY_JSON)
configure_file(scene_file/builtin_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp @ONLY)

add_library(motorka_scene STATIC
  scene/camera.cpp
  scene/transform.cpp
  scene/object.cpp
  scene/scene.cpp
  scene/slice_scene.cpp
  scene/shadow_views.cpp
  scene/shadow_resolution.cpp
  scene/adaptive_tessellation.cpp
  scene/texture.cpp
  scene/animated_object.cpp
  scene/skin.cpp
  scene/morph.cpp
  scene/view_culling.cpp
  scene/work_budget.cpp
  ${MOTORKA_SCENE_READER_SOURCES}
  scene_file/scene_builder.cpp
  scene_file/luxo_scene.cpp
  scene_file/gallery_scene.cpp
  ${MOTORKA_GLTF_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp)
target_include_directories(motorka_scene PUBLIC ${MOTORKA_ENGINE_INCLUDES})
find_package(nlohmann_json REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)  # libtinygltf-dev
target_include_directories(motorka_scene SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
# KHR_draco_mesh_compression (libdraco-dev), linked statically: libdraco.so exports a tinygltf of
# its own, which would stand in for the one compiled here wherever it comes first in a link.
find_package(draco REQUIRED)
target_link_libraries(motorka_scene PUBLIC motorka_geometry motorka_image nlohmann_json::nlohmann_json PRIVATE draco::draco_static meshoptimizer::meshoptimizer ${MOTORKA_WARNINGS})

# The magma colour map of the error maps, from Debian's python3-matplotlib (cmake/magma_table.py).
find_program(MOTORKA_PYTHON3 python3 REQUIRED)
find_file(MOTORKA_MATPLOTLIB_COLORMAPS _cm_listed.py PATHS /usr/lib/python3/dist-packages/matplotlib REQUIRED
          DOC "matplotlib's listed colour maps (Debian's python3-matplotlib)")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/magma_table.cpp
                   COMMAND ${MOTORKA_PYTHON3} ${PROJECT_SOURCE_DIR}/cmake/magma_table.py ${MOTORKA_MATPLOTLIB_COLORMAPS}
                           ${CMAKE_CURRENT_BINARY_DIR}/magma_table.cpp
                   DEPENDS ${PROJECT_SOURCE_DIR}/cmake/magma_table.py ${MOTORKA_MATPLOTLIB_COLORMAPS}
                   COMMENT "Reading the magma colour map from python3-matplotlib")
add_library(motorka_image STATIC image/image.cpp image/image_decode.cpp image/output_file.cpp image/input_file.cpp image/input_paths.cpp
            image/compare.cpp image/flip.cpp image/flip_stats.cpp image/error_map.cpp image/png_encode.cpp image/png_queue.cpp image/run_deflate.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/magma_table.cpp)
target_include_directories(motorka_image PUBLIC ${MOTORKA_ENGINE_INCLUDES})
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# Textures are decoded by libpng and libjpeg-turbo (image_decode.cpp), prebuilt Debian libraries
# that the fuzz build cannot instrument: fuzz_texture sees motorka's side of them.
# PNG files are written with libdeflate (png_encode.cpp, libdeflate-dev).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(motorka_image PUBLIC Threads::Threads PRIVATE PNG::PNG JPEG::JPEG PkgConfig::LIBDEFLATE ${MOTORKA_WARNINGS})

add_library(motorka_gpu STATIC
  gpu/error.cpp
  gpu/unique.cpp
  gpu/context.cpp
  gpu/memory.cpp
  gpu/barriers.cpp
  gpu/descriptors.cpp
  gpu/pipeline.cpp
  gpu/embedded_shaders.cpp
  gpu/offscreen_target.cpp
  gpu/texture.cpp
  gpu/swapchain.cpp
  gpu/glfw_surface.cpp)
target_include_directories(motorka_gpu PUBLIC ${MOTORKA_ENGINE_INCLUDES})
target_link_libraries(motorka_gpu PUBLIC Vulkan::Vulkan motorka_image motorka_shaders PRIVATE glfw ${MOTORKA_WARNINGS})

add_library(motorka_render STATIC
  render/gpu_mesh.cpp
  render/renderer.cpp
  render/draw_batches.cpp
  render/frame_recording.cpp
  render/frame_shadows.cpp
  render/pipeline_cache.cpp
  render/shadow_maps.cpp
  render/shadow_plan.cpp
  render/offscreen_renderer.cpp)
target_include_directories(motorka_render PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/shaders_glsl>)
target_link_libraries(motorka_render PUBLIC motorka_scene motorka_gpu PRIVATE ${MOTORKA_WARNINGS})

# The window's side: presenting to a swapchain and the Dear ImGui overlay over it. ImGui's GLFW and
# Vulkan backends are built from the sources that Debian's libimgui-dev ships among its examples
# (its own archive's copies are left out: ours are compiled with this project's Vulkan headers).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(MOTORKA_IMGUI_BACKENDS imgui_impl_vulkan.cpp PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED
          DOC "Dear ImGui's backend sources (libimgui-dev)")
add_library(motorka_imgui_backends STATIC ${MOTORKA_IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${MOTORKA_IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
target_include_directories(motorka_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(motorka_imgui_backends PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)
target_compile_options(motorka_imgui_backends PRIVATE -w)  # third-party code, as shipped
# Its Vulkan calls go through the functions the overlay hands it (render/overlay.cpp): a few of them
# clear a failed creation's handle, which the backend's buffer resizing relies on.
target_compile_definitions(motorka_imgui_backends PRIVATE VK_NO_PROTOTYPES)
add_library(motorka_present STATIC render/presenter.cpp render/overlay.cpp)
target_include_directories(motorka_present PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/shaders_glsl>)
target_link_libraries(motorka_present PUBLIC motorka_render motorka_imgui_backends PRIVATE ${MOTORKA_WARNINGS})

# The ground truth (reference/reference_renderer.hpp): exact geometry traced with Intel Embree 3
# (Debian's libembree-dev), the closed-form caster beside it as its oracle.
find_package(embree 3 REQUIRED)
add_library(motorka_reference STATIC reference/ray.cpp reference/surface_refinement.cpp reference/surface_shading.cpp
            reference/traced_scene.cpp reference/reference_renderer.cpp reference/ray_caster.cpp
            reference/point_line_raster.cpp)
target_link_libraries(motorka_reference PUBLIC motorka_scene PRIVATE embree Threads::Threads ${MOTORKA_WARNINGS})

# The error budget (--max-flip): per-object choices planned from a model that measured frames calibrate.
add_library(motorka_budget STATIC budget/allocation.cpp budget/flip_attribution.cpp budget/error_model.cpp budget/cost_model.cpp
            budget/budget_renderer.cpp)
target_link_libraries(motorka_budget PUBLIC motorka_render motorka_reference PRIVATE ${MOTORKA_WARNINGS})

add_library(motorka_bench STATIC bench/statistics.cpp bench/comparison.cpp bench/plot.cpp)
target_include_directories(motorka_bench PUBLIC ${MOTORKA_ENGINE_INCLUDES})
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # the plots (libcairo2-dev)
target_link_libraries(motorka_bench PUBLIC motorka_image PRIVATE PkgConfig::CAIRO ${MOTORKA_WARNINGS})

# The whole engine as one target: what a program of its own links (examples/hello_scene).
add_library(motorka_engine INTERFACE)
target_link_libraries(motorka_engine INTERFACE motorka_render motorka_reference motorka_budget)

include(install.cmake)
