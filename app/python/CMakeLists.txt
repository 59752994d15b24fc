# The Python module `motorka` (docs/python.md): pybind11 bindings over motorka_cli, so that a frame
# from Python is the frame `render` draws. Built into build/python/motorka (importable there with
# PYTHONPATH=build/python, as the tests do) and installed into the interpreter's dist-packages.
#
# Debian's interpreter first: the module is built for the Python whose NumPy and pybind11 are
# Debian's (a virtual environment or pyenv ahead of it on the PATH would have neither).
find_program(MOTORKA_PYTHON_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MOTORKA_PYTHON_EXECUTABLE)
  find_program(MOTORKA_PYTHON_EXECUTABLE python3 REQUIRED)
endif()
set(PYTHON_EXECUTABLE ${MOTORKA_PYTHON_EXECUTABLE} CACHE FILEPATH "The Python the module is built for" FORCE)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(motorka_python module.cpp python_scene.cpp python_images.cpp)
set_target_properties(motorka_python PROPERTIES OUTPUT_NAME _motorka LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/motorka)
target_link_libraries(motorka_python PRIVATE motorka_cli motorka_warnings)
target_compile_definitions(motorka_python PRIVATE MOTORKA_VERSION="${PROJECT_VERSION}")
# The package's Python half, copied beside the module whenever it changes (CMake reruns on it).
configure_file(motorka/__init__.py ${PROJECT_BINARY_DIR}/python/motorka/__init__.py COPYONLY)
configure_file(motorka/py.typed ${PROJECT_BINARY_DIR}/python/motorka/py.typed COPYONLY)  # PEP 561: the package is typed

# Where `cmake --install` puts the package: the interpreter's dist-packages (Debian's layout;
# elsewhere site-packages) under the install prefix. Set MOTORKA_PYTHON_INSTALL_DIR to choose.
execute_process(COMMAND ${MOTORKA_PYTHON_EXECUTABLE} -c
                "import sys, sysconfig; v = sysconfig.get_python_version(); d = 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'; print(f'lib/python{v}/{d}')"
                OUTPUT_VARIABLE motorka_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(MOTORKA_PYTHON_INSTALL_DIR ${motorka_python_dir} CACHE STRING "Where the Python package is installed, under the prefix")
install(TARGETS motorka_python LIBRARY DESTINATION ${MOTORKA_PYTHON_INSTALL_DIR}/motorka)
install(FILES motorka/__init__.py motorka/py.typed DESTINATION ${MOTORKA_PYTHON_INSTALL_DIR}/motorka)
