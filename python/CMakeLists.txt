# The Python module colony: the C extension colony._colony over the public API (include/colony.h) with the numpy
# C API, and its Python half (colony/__init__.py, colony/theory.py). Built into BUILD/python/colony (the tests
# import it from BUILD/python); `cmake --install` puts it in PREFIX/lib/python3.X/site-packages/colony, the user
# site of Python when PREFIX is ~/.local (docs/library.md, "As a library").
Python3_add_library(_colony MODULE _colony.c)
target_link_libraries(_colony PRIVATE colony_pictures colony_sim colony_render Python3::NumPy)
set_target_properties(_colony PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/colony)
foreach(f __init__.py theory.py)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/colony/${f} ${CMAKE_BINARY_DIR}/python/colony/${f} COPYONLY)
endforeach()
set(COLONY_PYTHON_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages" CACHE STRING
    "where cmake --install puts the Python module colony, under the prefix")
install(TARGETS _colony LIBRARY DESTINATION ${COLONY_PYTHON_DIR}/colony)
install(FILES colony/__init__.py colony/theory.py DESTINATION ${COLONY_PYTHON_DIR}/colony)
