# The viewer's tests read back pixels of frames rendered offscreen by Mesa llvmpipe under a
# private Xvfb (with_xvfb.sh, used as the tests' launcher for discovery and runs alike).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(viewer_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/../support/sanitizer_defaults.cpp)
target_link_libraries(viewer_tests PRIVATE viper::viewer viper::simulators GTest::gtest
                      GTest::gtest_main)
target_include_directories(viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
viper_set_warnings(viewer_tests)
set_target_properties(viewer_tests PROPERTIES CROSSCOMPILING_EMULATOR
                      ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh)
gtest_discover_tests(viewer_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 120)

# `viper view` headless, as a user runs it: a few frames of a small scene, the last one as PNG.
add_test(NAME viewer.cli_headless_screenshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view
                 ${PROJECT_SOURCE_DIR}/tests/cli/data/small_scene.json --frames 3 --size 320x180
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/view_small_scene.png --stereo anaglyph)
set_tests_properties(viewer.cli_headless_screenshot PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "viewer: 3 frames.*view: [0-9]+ steps simulated, screenshot")
add_test(NAME viewer.cli_unknown_effect_is_named
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view --frames 1
                 --effects shadows,bloom)
set_tests_properties(viewer.cli_unknown_effect_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown effect 'bloom' \\(known: shadows, environment")
# An SPH scene (docs/sph.md) is simulated by the SPH simulator and its particles drawn as
# spheres coloured by pressure.
add_test(NAME viewer.cli_headless_sph_screenshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view
                 ${PROJECT_SOURCE_DIR}/tests/cli/data/small_sph_scene.json --frames 3
                 --size 320x180 --colour pressure --colour-max 500
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/view_small_sph_scene.png)
set_tests_properties(viewer.cli_headless_sph_screenshot PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "768 fluid.*viewer: 3 frames.*view: [0-9]+ steps simulated, screenshot")
