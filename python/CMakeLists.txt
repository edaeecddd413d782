# The Python package `kolsky` (docs/python.md): the compiled part _kolsky (pybind11) and the modules
# of python/kolsky, put together in build/python/kolsky (importable with PYTHONPATH=build/python).
# `cmake --install build --component python --prefix P` installs it into P's user site-packages
# (P = ~/.local: importable as it is; another P: with PYTHONUSERBASE=P), with the kolsky program
# beside it for sweeps. Debian's python3 when there is one: numpy, h5py, pandas and matplotlib are its.
if(EXISTS /usr/bin/python3 AND NOT DEFINED PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the kolsky package is built for")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "kolsky: pybind11 not found (Debian: pybind11-dev): no Python package")
  return()
endif()
pybind11_add_module(_kolsky MODULE kolsky_module.cpp)
target_link_libraries(_kolsky PRIVATE kolsky_loadings kolsky_studies)
target_compile_definitions(_kolsky PRIVATE KOLSKY_BUILD_PROGRAM="$<TARGET_FILE:kolsky>")
set(package_dir ${CMAKE_BINARY_DIR}/python/kolsky)
set_target_properties(_kolsky PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kolsky/*.py)
add_custom_target(kolsky_python ALL
                  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_sources} ${package_dir}
                  DEPENDS ${package_sources} _kolsky kolsky
                  COMMENT "kolsky Python package in ${package_dir}")
# The user site of a prefix, as Python names it (lib/python3.X/site-packages).
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c
                        "import sysconfig; print(sysconfig.get_path('platlib', 'posix_user', vars={'userbase': ''}).lstrip('/'))"
                OUTPUT_VARIABLE site_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS _kolsky LIBRARY DESTINATION ${site_packages}/kolsky COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${package_sources} DESTINATION ${site_packages}/kolsky COMPONENT python EXCLUDE_FROM_ALL)
install(PROGRAMS $<TARGET_FILE:kolsky> DESTINATION ${site_packages}/kolsky/bin COMPONENT python EXCLUDE_FROM_ALL)
