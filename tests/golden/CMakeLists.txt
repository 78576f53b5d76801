# Golden trajectories: the test compares PoCL runs with the files here; make_golden
# (README.md) regenerates them from the double CPU reference and is never run by ctest.
set(scenarios ${CMAKE_CURRENT_SOURCE_DIR}/../simulators/dem/dem_scenarios.cpp)
add_executable(golden_tests golden_test.cpp golden_cases.cpp sph_golden_test.cpp
               sph_golden_cases.cpp ${scenarios}
               ${CMAKE_CURRENT_SOURCE_DIR}/../support/sanitizer_defaults.cpp)
target_link_libraries(golden_tests PRIVATE viper::simulators GTest::gtest GTest::gtest_main)
target_include_directories(golden_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(golden_tests PRIVATE VIPER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
viper_set_warnings(golden_tests)
viper_register_gtest(golden_tests TIMEOUT 300)

add_executable(make_golden tools/make_golden.cpp golden_cases.cpp sph_golden_cases.cpp
               ${scenarios})
target_link_libraries(make_golden PRIVATE viper::simulators)
target_include_directories(make_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
viper_set_warnings(make_golden)
