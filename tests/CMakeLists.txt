# Every test prints one line per check and closes with "N passed, M failed".
foreach(t test_core test_physics test_h5_roundtrip test_render test_theory test_stability test_analysis test_rest)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.c)
    add_executable(${t} ${t}.c)
    target_link_libraries(${t} PRIVATE colony_sim colony_render)
    add_test(NAME ${t} COMMAND ${t})
  endif()
endforeach()

foreach(t test_scene_errors test_h5_kill test_run_cli test_movie test_analyze test_rings test_scene_doc test_cli test_auto test_dispersion test_restart test_join test_nothing_lost test_bad_files test_sweep test_sweep_mpi test_export test_xdmf test_gl_backends test_sleep test_exit_codes test_readme)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
    add_test(NAME ${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:colony> ${CMAKE_CURRENT_BINARY_DIR}/${t}.tmp)
  endif()
endforeach()

# docs/file-format.md's schema tables against the field tables they are generated from (sim/fields.h,
# h5/schema.h); regenerate them with build/tests/test_schema_doc --update docs/file-format.md
add_executable(test_schema_doc test_schema_doc.c)
target_link_libraries(test_schema_doc PRIVATE colony_sim)
add_test(NAME test_schema_doc COMMAND test_schema_doc ${CMAKE_SOURCE_DIR}/docs/file-format.md)

# the run loop's thread choice (api/threads.h, internal) on a simulated clock
add_executable(test_threads test_threads.c)
target_link_libraries(test_threads PRIVATE colony_sim)
add_test(NAME test_threads COMMAND test_threads)

# Two threads, and idle threads that sleep instead of spinning: on a busy two-core machine spinning
# threads steal the core the working one needs (measured: 30x slower runs while other jobs ran).
get_property(all_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")

# examples/ built against an install of this build tree (find_package(colony)) and run
add_test(NAME test_example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_example.sh $<TARGET_FILE:colony>
         ${CMAKE_CURRENT_BINARY_DIR}/test_example.tmp ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(test_example PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")

# the architecture's rules on the built objects and the sources (sim/'s call graph has no cycle, no I/O)
add_test(NAME test_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.sh $<TARGET_FILE:colony>
         ${CMAKE_CURRENT_BINARY_DIR}/test_layers.tmp ${CMAKE_SOURCE_DIR} $<TARGET_OBJECTS:colony_sim>
         COMMAND_EXPAND_LISTS)

# the Python module (python/tests, pytest) against the colony command it wraps
if(TARGET _colony)
  add_test(NAME test_python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(test_python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;COLONY=$<TARGET_FILE:colony>;COLONY_SRC=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
