# VK_LAYER_MOTORKA_fault (fault_layer.cpp): built for the tests only, found through the manifest
# written beside it (VK_LAYER_PATH names this folder).
find_file(MOTORKA_VK_XML vk.xml HINTS ${Vulkan_INCLUDE_DIR}/../share/vulkan/registry REQUIRED
          DOC "The Vulkan registry (Debian package libvulkan-dev)")
set(commands ${CMAKE_CURRENT_BINARY_DIR}/generated/fault_layer_commands.inc)
add_custom_command(OUTPUT ${commands}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gen_fault_layer.py ${MOTORKA_VK_XML}
          ${Vulkan_INCLUDE_DIR}/vulkan/vulkan_core.h ${commands}
  DEPENDS gen_fault_layer.py ${MOTORKA_VK_XML}
  COMMENT "Fault layer: wrappers for the fallible commands of vk.xml")

add_library(VkLayer_motorka_fault MODULE fault_layer.cpp ${commands})
target_include_directories(VkLayer_motorka_fault PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(VkLayer_motorka_fault PRIVATE Vulkan::Headers)
set_target_properties(VkLayer_motorka_fault PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/layer
                                                     CXX_VISIBILITY_PRESET hidden)

set(MOTORKA_FAULT_LAYER_LIBRARY $<TARGET_FILE:VkLayer_motorka_fault>)
file(READ fault_layer.json.in manifest)
string(CONFIGURE "${manifest}" manifest @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layer/VkLayer_motorka_fault.json CONTENT "${manifest}")
set(MOTORKA_FAULT_LAYER_DIR ${CMAKE_CURRENT_BINARY_DIR}/layer PARENT_SCOPE)

# A tiny Vulkan program whose fallible calls the layer's own test counts by hand.
add_executable(fault_probe fault_probe.cpp)
target_link_libraries(fault_probe PRIVATE Vulkan::Vulkan)
