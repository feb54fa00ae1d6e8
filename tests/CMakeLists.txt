# Every test prints one line per check and closes with "N passed, M failed".
foreach(t test_core test_physics test_h5_roundtrip test_render test_theory test_stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.c)
    add_executable(${t} ${t}.c)
    target_link_libraries(${t} PRIVATE colony_sim colony_render)
    add_test(NAME ${t} COMMAND ${t})
  endif()
endforeach()

foreach(t test_scene_errors test_h5_kill test_run_cli test_movie test_analyze test_rings test_scene_doc test_cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
    add_test(NAME ${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:colony> ${CMAKE_CURRENT_BINARY_DIR}/${t}.tmp)
  endif()
endforeach()

# Two threads, and idle threads that sleep instead of spinning: on a busy two-core machine spinning
# threads steal the core the working one needs (measured: 30x slower runs while other jobs ran).
get_property(all_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
