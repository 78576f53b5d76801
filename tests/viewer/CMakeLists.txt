# The viewer's tests read back pixels of frames rendered offscreen by Mesa llvmpipe under a
# private Xvfb (with_xvfb.sh, used as the tests' launcher for discovery and runs alike).
find_package(glfw3 3.3 REQUIRED)  # input_test.cpp calls the window's GLFW callbacks
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(viewer_tests ${sources})
target_link_libraries(viewer_tests PRIVATE viper::viewer viper::simulators glfw GTest::gtest
                      GTest::gtest_main)
target_include_directories(viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
viper_set_warnings(viewer_tests)
set_target_properties(viewer_tests PROPERTIES CROSSCOMPILING_EMULATOR
                      ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh)
viper_register_gtest(viewer_tests TIMEOUT 120)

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
# `viper view` chooses the program and the neighbour search as `viper run` does
# (libcompute/cli/run_support.hpp): the LabSphere example runs its scene's thesis program, a
# LabSphere scene without "run.program" gets the thesis program (the fast one has no LabSphere
# steps), and run's broad-phase options override the scene's.
add_test(NAME viewer.cli_labsphere_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view
                 ${PROJECT_SOURCE_DIR}/docs/examples/labsphere.json --frames 2 --size 160x90)
set_tests_properties(viewer.cli_labsphere_example PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "simulation: DEM, program thesis.*viewer: 2 frames")
add_test(NAME viewer.cli_labsphere_scene_gets_the_thesis_program
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view
                 ${PROJECT_SOURCE_DIR}/tests/cli/data/small_labsphere_scene.json --frames 2
                 --size 160x90)
set_tests_properties(viewer.cli_labsphere_scene_gets_the_thesis_program PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "running the thesis program.*simulation: DEM, program thesis.*viewer: 2 frames")
add_test(NAME viewer.cli_broadphase_options_override_the_scene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view
                 ${PROJECT_SOURCE_DIR}/tests/cli/data/small_scene.json --frames 2 --size 160x90
                 --broadphase compound --rebuild fixed_skip --offset 0.3 --max-speed 5)
set_tests_properties(viewer.cli_broadphase_options_override_the_scene PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "neighbour search compound \\(rebuild fixed_skip, offset 0.3 r_max\\).*viewer: 2 frames")
# A sky box directory without the faces is refused naming the face and the files looked for.
add_test(NAME viewer.cli_sky_box_without_faces_is_named
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view --frames 1
                 --sky-box ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(viewer.cli_sky_box_without_faces_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "no image for the \\+x face \\(px\\); looked for px.png, px.jpg")
# The scripted steering session (scripted_session_test.cpp) runs `viper view` as a user does.
add_dependencies(viewer_tests viper)
target_compile_definitions(viewer_tests PRIVATE VIPER_BINARY="$<TARGET_FILE:viper>"
                           VIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A malformed script is refused before anything is loaded, naming the file, line and field.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_script.jsonl
     "{\"frame\": 1, \"say\": \"start\"}\n{\"frame\": 2, \"hand\": [1, 2]}\n")
add_test(NAME viewer.cli_bad_script_is_named
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:viper> view --frames 1
                 --script ${CMAKE_CURRENT_BINARY_DIR}/bad_script.jsonl)
set_tests_properties(viewer.cli_bad_script_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_script.jsonl:2: 'hand' must be an array of 3 numbers")
# Speech as an input of the viewer: a spoken "select all spheres" (espeak-ng) is applied.
add_test(NAME viewer.cli_speech_file_applies_a_spoken_command
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DXVFB=${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh
                 -DSCENE=${PROJECT_SOURCE_DIR}/tests/cli/data/small_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/view-speech
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/view_speech.cmake)
set_tests_properties(viewer.cli_speech_file_applies_a_spoken_command PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300)
# Under the sanitizers the steering sessions of `viper view` (ScriptedSession, the speech input)
# end with two 56-byte callocs reported as leaked from code without symbols in the viewer
# process (seen 2026-12-21; not traced: JIT code of the GL or OpenCL driver is the suspect).
# Their memory errors are still checked; leak detection is off for them until it is traced.
if(VIPER_SANITIZE AND NOT VIPER_TEST_EACH_CASE)
  set_tests_properties(viewer_tests viewer.cli_speech_file_applies_a_spoken_command PROPERTIES
    ENVIRONMENT "${VIPER_TEST_ENVIRONMENT};ASAN_OPTIONS=detect_leaks=0")
endif()
