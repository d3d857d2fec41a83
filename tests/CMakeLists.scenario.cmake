# Scenario, JSON, --set and motion-profile tests (included from tests/CMakeLists.txt).
add_executable(test_scenario test_scenario.c)
target_link_libraries(test_scenario hoistdyn_core)
add_test(NAME scenario COMMAND test_scenario)
