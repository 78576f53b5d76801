# Script mode: frames are written at step 0, at every multiple of --every and at the last step,
# so a run shorter than the interval still leaves its first and last state; the run says so
# before it starts and the summary lists what was written.
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

# The frames in `folder`, by file name.
function(expect_frames folder)
  file(GLOB found RELATIVE ${folder} ${folder}/small_*)
  list(SORT found)
  if(NOT "${found}" STREQUAL "${ARGN}")
    message(FATAL_ERROR "${folder}: expected the frames ${ARGN}, found ${found}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})

# 10 steps, a frame every 50: the first and the last state.
run(${VIPER} run ${SCENE} --steps 10 --every 50 --out ${WORK}/short)
expect_frames(${WORK}/short small_00000000.vtp small_00000010.vtp)
if(NOT err MATCHES "note: the run \\(steps 0 to 10\\) reaches no multiple of the frame interval, 50 steps: frames of its first and last step only")
  message(FATAL_ERROR "no note that the interval is longer than the run:\n${err}")
endif()
if(NOT out MATCHES "output +2 frames in [^\n]*short/ \\(ParaView: [^\n]*short/small.pvd\\), steps 0 to 10\n")
  message(FATAL_ERROR "the summary does not say what was written:\n${out}")
endif()

# 25 steps, a frame every 10: 0, 10, 20 and the last, 25.
run(${VIPER} run ${SCENE} --steps 25 --every 10 --format csv --out ${WORK}/off-grid -q)
expect_frames(${WORK}/off-grid small_00000000.csv small_00000010.csv small_00000020.csv
              small_00000025.csv)
if(NOT out MATCHES "output +4 frames in [^\n]*off-grid/, steps 0 to 25\n")
  message(FATAL_ERROR "the summary does not say what was written:\n${out}")
endif()

# The folder is not left locked.
if(EXISTS ${WORK}/off-grid/.viper.lock)
  message(FATAL_ERROR "the run left its lock file behind")
endif()
