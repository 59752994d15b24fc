# `cmake --install build --prefix P`: the engine's static libraries, its public headers (no Vulkan
# in them: the GPU backend's headers stay behind) and two ways to find them, a CMake package
# (find_package(motorka) -> motorka::engine) and a pkg-config file (motorka.pc).
if(MOTORKA_FUZZ)
  return()  # instrumented libraries are for the fuzz targets only
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(motorka_installed_libraries motorka_geometry motorka_image motorka_scene motorka_shaders motorka_gpu
    motorka_render motorka_reference motorka_budget motorka_engine)
foreach(library IN LISTS motorka_installed_libraries)
  string(REPLACE "motorka_" "" short_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${short_name})
endforeach()
install(TARGETS ${motorka_installed_libraries} EXPORT motorkaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motorka)

# Public headers: the plain C++ layers whole, and of the renderer only its Vulkan-free face.
install(FILES motorka.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motorka)
foreach(layer geometry scene scene_file image budget)
  install(DIRECTORY ${layer} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motorka FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES render/renderer.hpp render/offscreen_renderer.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motorka/render)
install(FILES reference/ray.hpp reference/ray_caster.hpp reference/reference_renderer.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motorka/reference)

set(motorka_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/motorka)
install(EXPORT motorkaTargets NAMESPACE motorka:: DESTINATION ${motorka_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/motorkaConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/motorkaConfig.cmake INSTALL_DESTINATION ${motorka_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/motorkaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/motorkaConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/motorkaConfigVersion.cmake
        DESTINATION ${motorka_cmake_dir})

# pkg-config: the libraries are static, so everything they use is in Libs and Requires. The prefix
# is found from the file's own place (the install prefix is only known at install time).
file(RELATIVE_PATH motorka_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${PROJECT_SOURCE_DIR}/cmake/motorka.pc.in ${CMAKE_CURRENT_BINARY_DIR}/motorka.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/motorka.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
