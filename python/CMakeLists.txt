# The Python module `herdbench` (docs/python.md): the pybind11 extension
# herdbench._core under the pure-Python package python/herdbench/. Built
# into <build>/python/herdbench, so PYTHONPATH=<build>/python imports it
# from the build tree; installed under HERDBENCH_PYTHON_INSTALL_DIR.
# Not installed as C++: this folder's headers and bench/'s are included from
# the source root ("python/...", "bench/..."), the public ones as
# <herdbench/...>.
include_directories(${PROJECT_SOURCE_DIR})

add_library(herdbench_python_bindings STATIC
  override_pairs.cc
  python_problem.cc)
target_link_libraries(herdbench_python_bindings PUBLIC herdbench_sim
                      pybind11::headers Python::Module)

pybind11_add_module(herdbench_python MODULE NO_EXTRAS
  core_module.cc
  simulation_bindings.cc
  solver_bindings.cc
  testset_bindings.cc)
target_link_libraries(herdbench_python PRIVATE herdbench_python_bindings
                      herdbench_listing herdbench_testset herdbench_sim)
set_target_properties(herdbench_python PROPERTIES
  OUTPUT_NAME _core
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/herdbench)

# The pure-Python part, copied next to the extension at every build.
set(_herdbench_python_sources herdbench/__init__.py)
foreach(_file IN LISTS _herdbench_python_sources)
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/python/${_file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${_file}
            ${PROJECT_BINARY_DIR}/python/${_file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_file}
    VERBATIM)
  list(APPEND _herdbench_python_outputs ${PROJECT_BINARY_DIR}/python/${_file})
endforeach()
add_custom_target(herdbench_python_package ALL DEPENDS ${_herdbench_python_outputs})
add_dependencies(herdbench_python herdbench_python_package)

install(TARGETS herdbench_python
        LIBRARY DESTINATION ${HERDBENCH_PYTHON_INSTALL_DIR}/herdbench)
install(FILES ${_herdbench_python_sources}
        DESTINATION ${HERDBENCH_PYTHON_INSTALL_DIR}/herdbench)
