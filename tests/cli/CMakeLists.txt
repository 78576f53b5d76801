# The `viper` command as a user runs it.
add_test(NAME cli.info_runs_the_self_check COMMAND viper info --elements 65536)
set_tests_properties(cli.info_runs_the_self_check PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "self-check: PASSED")

# With no OpenCL platform registered (ocl-icd reads vendors from OCL_ICD_VENDORS), the error
# says so and how to install PoCL.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/no-opencl-vendors)
add_test(NAME cli.info_without_opencl_explains_how_to_install_pocl COMMAND viper info)
set_tests_properties(cli.info_without_opencl_explains_how_to_install_pocl PROPERTIES
  ENVIRONMENT "OCL_ICD_VENDORS=${CMAKE_CURRENT_BINARY_DIR}/no-opencl-vendors"
  PASS_REGULAR_EXPRESSION "no OpenCL platform found.*apt-get install pocl-opencl-icd")

add_test(NAME cli.unknown_device_lists_the_devices COMMAND viper info --device no-such-device)
set_tests_properties(cli.unknown_device_lists_the_devices PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "device selector 'no-such-device'.*Devices:")

# `viper run` on the embedded default scene: progress, summary.
add_test(NAME cli.run_default_scene COMMAND viper run --steps 20)
set_tests_properties(cli.run_default_scene PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "summary after step 20.*kinetic energy.*max overlap.*max velocity")

# One `viper` command offers the compute subcommands (libcompute/cli) and, with the viewer, the
# screen's (viewer/cli), each registered from its own layer.
add_test(NAME cli.help_lists_every_subcommand COMMAND viper --help)
if(VIPER_BUILD_VIEWER)
  set(expected_subcommands "info +List OpenCL.*run +Run a DEM or SPH scene.*view +Simulate")
else()
  set(expected_subcommands "info +List OpenCL.*run +Run a DEM or SPH scene")
endif()
set_tests_properties(cli.help_lists_every_subcommand PROPERTIES
  PASS_REGULAR_EXPRESSION "${expected_subcommands}")

# The first line of a run says where its frames go (or that none are written); the summary says
# what was written where.
add_test(NAME cli.run_says_first_where_frames_go
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json --steps 10 --every 5
                 --out ${CMAKE_CURRENT_BINARY_DIR}/first-line-frames)
set_tests_properties(cli.run_says_first_where_frames_go PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "^output: frames every 5 steps in [^\n]*first-line-frames/ as vtp \\(ParaView: [^\n]*first-line-frames/small.pvd\\)\n.*output +3 frames in [^\n]*first-line-frames/ \\(ParaView: ")
add_test(NAME cli.run_says_first_that_no_frames_are_written
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json --steps 1
                 --checkpoint ${CMAKE_CURRENT_BINARY_DIR}/first-line.ckpt)
set_tests_properties(cli.run_says_first_that_no_frames_are_written PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "^output: no frames \\(--out DIR --every K writes them\\); checkpoint [^\n]*first-line.ckpt at the end\n.*output +no frames; checkpoint [^\n]*first-line.ckpt")

# A program the scene's simulator does not have is refused before any device work.
add_test(NAME cli.run_refuses_a_program_of_another_simulator
         COMMAND viper run ${PROJECT_SOURCE_DIR}/docs/examples/sph_dam_break.json --steps 1
                 --program thesis)
set_tests_properties(cli.run_refuses_a_program_of_another_simulator PROPERTIES
  PASS_REGULAR_EXPRESSION "--program thesis: SPH scenes run the programs readable, fast")

# A bad scene is refused naming the file, the JSON path and the reason.
add_test(NAME cli.run_bad_scene_names_the_field
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scene.json --steps 1)
set_tests_properties(cli.run_bad_scene_names_the_field PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_scene.json: datasets\\[0\\]\\.groups\\[0\\]\\.radius: must be > 0")

# Frames in every format, and a restart from a checkpoint that continues bit-identically.
add_test(NAME cli.run_frames_and_restart_bit_identically
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/restart
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.cmake)
set_tests_properties(cli.run_frames_and_restart_bit_identically PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")

# The neighbour search is chosen on the command line (over the scene's run.broadphase), with
# its rebuild rule; the summary says what ran.
add_test(NAME cli.run_with_a_chosen_broadphase_and_rebuild_rule
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json --steps 200 -q
                 --broadphase compound --rebuild fixed_skip --offset 0.3 --max-speed 5)
set_tests_properties(cli.run_with_a_chosen_broadphase_and_rebuild_rule PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "neighbour search +compound, rebuild fixed_skip, offset 0.3 r_max: [0-9]+ builds, 0 late")

add_test(NAME cli.run_unknown_broadphase_lists_the_methods
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json --steps 1
                 --broadphase octree)
set_tests_properties(cli.run_unknown_broadphase_lists_the_methods PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "unknown broad phase 'octree' \\(known: binning, neighbour_lists, compound, uniform_grid, hash_grid, projected_grid\\)")

# SPH scenes (docs/sph.md): the example dam break runs, writes frames with density and pressure,
# and reports the fluid; an SPH scene refuses DEM-only frame formats.
add_test(NAME cli.run_sph_dam_break_writes_density_and_pressure
         COMMAND viper run ${PROJECT_SOURCE_DIR}/docs/examples/sph_dam_break.json --steps 40
                 --every 20 --format csv --out ${CMAKE_CURRENT_BINARY_DIR}/sph-frames)
set_tests_properties(cli.run_sph_dam_break_writes_density_and_pressure PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "fluid: 4800 particles.*summary after step 40.*density +min.*max pressure.*0 of 4 checks over a limit")
add_test(NAME cli.run_sph_frame_has_density_and_pressure_columns
         COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/sph-frames/sph_dam_break_00000040.csv)
set_tests_properties(cli.run_sph_frame_has_density_and_pressure_columns PROPERTIES
  DEPENDS cli.run_sph_dam_break_writes_density_and_pressure
  PASS_REGULAR_EXPRESSION "^id,x,y,z,[^\n]*density[^\n]*pressure")
add_test(NAME cli.run_sph_refuses_lammps_frames
         COMMAND viper run ${PROJECT_SOURCE_DIR}/docs/examples/sph_dam_break.json --steps 1
                 --every 1 --format lammps --out ${CMAKE_CURRENT_BINARY_DIR}/sph-lammps)
set_tests_properties(cli.run_sph_refuses_lammps_frames PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "SPH frames are written as vtp or csv")
# An SPH run restarted from its checkpoint continues bit for bit (docs/sph.md).
add_test(NAME cli.run_sph_restart_bit_identically
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_sph_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sph-restart "-DFORMATS=vtk csv"
                 -DPREFIX=small_sph -P ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.cmake)
set_tests_properties(cli.run_sph_restart_bit_identically PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")

# A checkpoint restarts only runs of the simulator that wrote it.
add_test(NAME cli.run_restart_refuses_another_simulators_checkpoint
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DDEM_SCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json
                 -DSPH_SCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_sph_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/restart-other
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/restart_other_simulator.cmake)
set_tests_properties(cli.run_restart_refuses_another_simulators_checkpoint PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")

# A checkpoint restarts only the scene that wrote it, unless --allow-other-scene.
add_test(NAME cli.run_restart_refuses_another_scenes_checkpoint
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/restart-other-scene
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/restart_other_scene.cmake)
set_tests_properties(cli.run_restart_refuses_another_scenes_checkpoint PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")

# A run that goes non-finite, or whose checks find dt over a limit, exits non-zero with the
# reason; no frame or checkpoint holds a non-finite value.
add_test(NAME cli.run_guards_exit_non_zero_and_write_nothing_broken
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSPH_SCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_sph_scene.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/guards
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_guards.cmake)
set_tests_properties(cli.run_guards_exit_non_zero_and_write_nothing_broken PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")

# The LabSphere example (docs/labsphere.md) runs (its scene asks for the thesis program) and
# reports the sinks' captured counts.
add_test(NAME cli.run_labsphere_example
         COMMAND viper run ${PROJECT_SOURCE_DIR}/docs/examples/labsphere.json --steps 50)
set_tests_properties(cli.run_labsphere_example PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "19 wedges, 2 sinks.*summary after step 50.*captured in sinks +0 0 \\(of 3 spheres\\)")
# A LabSphere scene without "run.program" runs the thesis program (the fast one has no
# LabSphere steps); `viper view` chooses the same way (tests/viewer).
add_test(NAME cli.run_labsphere_scene_gets_the_thesis_program
         COMMAND viper run ${CMAKE_CURRENT_SOURCE_DIR}/data/small_labsphere_scene.json --steps 50)
set_tests_properties(cli.run_labsphere_scene_gets_the_thesis_program PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "running the thesis program.*summary after step 50.*captured in sinks +0 \\(of 3 spheres\\)")

# ---- Refusals: absurd input is refused with one clear line and a non-zero exit status, before
# any step (expect_refusal.cmake); a number is never wrapped, a request for output never ignored.
# viper_cli_refusal(NAME "ARGUMENTS" "EXPECTED" [NOT_CREATED path] [LAUNCHER program]); ';' in a
# CMake argument splits it, so the expectations match it with '.'.
function(viper_cli_refusal name arguments expected)
  cmake_parse_arguments(PARSE_ARGV 3 refusal "" "NOT_CREATED;LAUNCHER" "")
  set(extra "")
  if(refusal_NOT_CREATED)
    list(APPEND extra "-DNOT_CREATED=${refusal_NOT_CREATED}")
  endif()
  if(refusal_LAUNCHER)
    list(APPEND extra "-DLAUNCHER=${refusal_LAUNCHER}")
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper> "-DARGUMENTS=${arguments}"
                   "-DEXPECTED=${expected}" ${extra}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_refusal.cmake)
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")
endfunction()
set(small ${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json)
set(count_range "expected a whole number from 0 to 9007199254740992\n")

# The subcommand: an unknown word is named, with the subcommands there are.
viper_cli_refusal(an_unknown_subcommand_is_named "bogus"
  "^viper: error: unknown subcommand 'bogus'. the subcommands are info, run")
viper_cli_refusal(a_missing_subcommand_lists_them ""
  "^viper: error: a subcommand is required. the subcommands are info, run")

# Counts: negative, fractional, exponent, beyond 2^64 or beyond 2^53 (the clock's exact range).
viper_cli_refusal(run_refuses_negative_steps "run ${small} --steps -1"
  "^viper: error: --steps: -1: ${count_range}")
viper_cli_refusal(run_refuses_steps_beyond_64_bits "run ${small} --steps 99999999999999999999"
  "^viper: error: --steps: 99999999999999999999: ${count_range}")
viper_cli_refusal(run_refuses_steps_in_exponent_form "run ${small} --steps 1e30"
  "^viper: error: --steps: 1e30: ${count_range}")
viper_cli_refusal(run_refuses_steps_beyond_the_clock "run ${small} --steps 9007199254740993"
  "^viper: error: --steps: 9007199254740993: ${count_range}")
viper_cli_refusal(run_refuses_a_fractional_step_count "run ${small} --steps 2.5"
  "^viper: error: --steps: 2.5: ${count_range}")
viper_cli_refusal(run_refuses_a_negative_frame_interval "run ${small} --every -1 --out unused"
  "^viper: error: --every: -1: ${count_range}")
viper_cli_refusal(run_refuses_a_negative_checkpoint_interval
  "run ${small} --checkpoint-every -1 --checkpoint unused.ckp"
  "^viper: error: --checkpoint-every: -1: ${count_range}")
viper_cli_refusal(info_refuses_a_negative_element_count "info --elements -1"
  "^viper: error: --elements: -1: expected a whole number from 1 to 67108864\n")
viper_cli_refusal(info_refuses_a_hexadecimal_element_count "info --elements 0x10"
  "^viper: error: --elements: 0x10: expected a whole number from 1 to 67108864\n")
# Reals: finite, in range of the float they are stored in, bounded below where physics says so.
viper_cli_refusal(run_refuses_a_nan_offset "run ${small} --offset nan"
  "^viper: error: --offset: nan: expected a finite number ≥ 0\n")
viper_cli_refusal(run_refuses_an_offset_beyond_float "run ${small} --offset 1e39"
  "^viper: error: --offset: 1e39: expected a finite number ≥ 0\n")
viper_cli_refusal(run_refuses_an_infinite_max_speed "run ${small} --max-speed inf"
  "^viper: error: --max-speed: inf: expected a finite number > 0\n")
viper_cli_refusal(run_refuses_a_zero_max_speed "run ${small} --max-speed 0"
  "^viper: error: --max-speed: 0: expected a finite number > 0\n")

# Output asked for but not written is refused, before anything is created.
viper_cli_refusal(run_refuses_out_without_an_interval
  "run ${small} --steps 1 --out ${CMAKE_CURRENT_BINARY_DIR}/refused-no-interval"
  "^viper: error: --out [^\n]*refused-no-interval: how often. add --every K"
  NOT_CREATED ${CMAKE_CURRENT_BINARY_DIR}/refused-no-interval)
viper_cli_refusal(run_refuses_every_0_with_out
  "run ${small} --steps 1 --every 0 --out ${CMAKE_CURRENT_BINARY_DIR}/refused-every-0"
  "^viper: error: --every 0 with --out [^\n]*refused-every-0: --every 0 writes no frames"
  NOT_CREATED ${CMAKE_CURRENT_BINARY_DIR}/refused-every-0)
# (CLI11 itself refuses an empty value.)
viper_cli_refusal(run_refuses_an_unnamed_frame_folder "run ${small} --steps 1 --every 5 --out ''"
  "^viper: error: --out: 1 required TEXT missing")
viper_cli_refusal(run_refuses_every_without_a_folder "run ${small} --steps 1 --every 5"
  "^viper: error: --every 5: frames need a folder: add --out DIR")
viper_cli_refusal(run_refuses_format_without_frames "run ${small} --steps 1 --format csv"
  "^viper: error: --format csv: no frames are written, so no format is used: add --out DIR --every K")
viper_cli_refusal(run_refuses_checkpoint_every_without_a_file
  "run ${small} --steps 1 --checkpoint-every 5"
  "^viper: error: --checkpoint-every 5: no checkpoint file to write: add --checkpoint FILE")
# An unwritable checkpoint path is found at the start, not after the steps; no folder is made.
viper_cli_refusal(run_refuses_a_checkpoint_in_a_missing_folder
  "run ${small} --checkpoint ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/run.ckp"
  "^viper: error: --checkpoint [^\n]*no-such-folder/run.ckp: cannot write [^\n]*: folder '[^\n]*no-such-folder' does not exist \\(checked before the first step"
  NOT_CREATED ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder)
viper_cli_refusal(run_refuses_a_checkpoint_that_is_a_folder
  "run ${small} --checkpoint ${CMAKE_CURRENT_BINARY_DIR}"
  "^viper: error: --checkpoint [^\n]*: cannot write [^\n]*: it is a folder")

if(VIPER_BUILD_VIEWER)
  viper_cli_refusal(view_refuses_negative_frames "view --frames -1"
    "^viper: error: --frames: -1: ${count_range}")
  viper_cli_refusal(view_refuses_a_nan_colour_bound "view --colour-max nan"
    "^viper: error: --colour-max: nan: expected a finite number\n")
  viper_cli_refusal(view_refuses_a_size_beyond_int "view --frames 1 --size 99999999999x10"
    "^viper: error: --size '99999999999x10': expected WIDTHxHEIGHT in pixels, e.g. 1280x720")
  viper_cli_refusal(view_refuses_a_screenshot_in_a_missing_folder
    "view --frames 1 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/view.png"
    "^viper: error: --screenshot [^\n]*view.png: cannot write [^\n]*: folder '[^\n]*no-such-folder' does not exist"
    NOT_CREATED ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder)
  viper_cli_refusal(view_refuses_an_empty_size "view --frames 1 --size 0x10"
    "^viper: error: --size '0x10': expected WIDTHxHEIGHT")
  # Beyond what OpenGL draws (Mesa llvmpipe under Xvfb: 16384), or for a window the screen
  # (with_xvfb.sh's is 640×480): the size, the limit and its source, not a raw X error.
  viper_cli_refusal(view_refuses_a_size_beyond_the_gl_limits
    "view ${small} --frames 1 --size 100000x100000"
    "viper: error: --size 100000x100000: window size 100000×100000 is larger than this display draws: at most [0-9]+×[0-9]+ \\(GL_MAX_VIEWPORT_DIMS [0-9]+×[0-9]+, GL_MAX_TEXTURE_SIZE [0-9]+, GL_MAX_RENDERBUFFER_SIZE [0-9]+ of "
    LAUNCHER ${PROJECT_SOURCE_DIR}/tests/viewer/with_xvfb.sh)
  viper_cli_refusal(view_refuses_a_window_larger_than_the_screen
    "view ${small} --size 1000x600"
    "viper: error: --size 1000x600: window size 1000×600 is larger than this display draws: at most 640×480 \\([^\n]*. the screen is 640×480\\). headless \\(--frames N\\) windows need not fit the screen"
    LAUNCHER ${PROJECT_SOURCE_DIR}/tests/viewer/with_xvfb.sh)
endif()

# ---- What was asked for is written, once, and said.
add_test(NAME cli.run_writes_the_first_and_the_last_frame
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper> -DSCENE=${small}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/last-frame
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_writes_the_last_frame.cmake)
add_test(NAME cli.run_locks_its_output_folder_and_clears_leftovers
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper> -DSCENE=${small}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/locked-folder
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_locks_the_output_folder.cmake)
set_tests_properties(cli.run_writes_the_first_and_the_last_frame
                     cli.run_locks_its_output_folder_and_clears_leftovers
                     PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")
# Any exception, not only viper::Error, ends in one message. (Not under the sanitizers, whose
# shadow memory needs more address space than the limit this test sets.)
if(NOT VIPER_SANITIZE)
  add_test(NAME cli.run_out_of_memory_ends_with_a_message
           COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper> -DSCENE=${small}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out-of-memory
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_out_of_memory.cmake)
endif()

# A steered run (phrases on stdin, recorded) and its --replay end bit-identically, on a DEM and
# an SPH scene, with selection, attribute and material changes, add, remove and gravity.
add_test(NAME cli.run_steered_dem_replays_bit_identically
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_scene.json -DSTEPS=80
                 -DPHRASES=${CMAKE_CURRENT_SOURCE_DIR}/data/steer_dem.txt -DEXPECTED=12
                 "-DEXPECTED_REPLY=dt = " -DWORK=${CMAKE_CURRENT_BINARY_DIR}/steer-dem
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/steer_replay.cmake)
add_test(NAME cli.run_steered_sph_replays_bit_identically
         COMMAND ${CMAKE_COMMAND} -DVIPER=$<TARGET_FILE:viper>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/small_sph_scene.json -DSTEPS=40
                 -DPHRASES=${CMAKE_CURRENT_SOURCE_DIR}/data/steer_sph.txt -DEXPECTED=9
                 "-DEXPECTED_REPLY=viscosity = " -DWORK=${CMAKE_CURRENT_BINARY_DIR}/steer-sph
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/steer_replay.cmake)
set_tests_properties(cli.run_steered_dem_replays_bit_identically
                     cli.run_steered_sph_replays_bit_identically PROPERTIES
                     ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}")
