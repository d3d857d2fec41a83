include(${CMAKE_CURRENT_SOURCE_DIR}/ref/CMakeLists.ref.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.scenario.cmake)

add_library(hd_fixtures STATIC fixtures.c)
target_link_libraries(hd_fixtures PUBLIC hoistdyn_core)

# One program per concern; each prints its checks and ends with "N passed, M failed".
function(hd_test name)
  add_executable(test_${name} test_${name}.c)
  target_link_libraries(test_${name} hd_fixtures hd_ref hoistdyn_core)
  add_test(NAME ${name} COMMAND test_${name})
endfunction()

hd_test(loop_frequencies)
hd_test(tipmass)
hd_test(lateral)
hd_test(static)
hd_test(integrator_order)
hd_test(jacobian)
hd_test(energy)
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:hoistdyn>)
hd_test(trip)
hd_test(failure)
