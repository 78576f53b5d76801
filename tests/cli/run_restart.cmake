# Script mode: checks `viper run` end to end.
# 1. 60 steps straight, checkpoint at the end (straight.ckp).
# 2. 30 steps with a checkpoint (half.ckp), then --restart half.ckp for 30 more (resumed.ckp).
# resumed.ckp must equal straight.ckp byte for byte (same device: docs/dem.md, determinism).
# 3. Frames in each format of FORMATS (default: all four) exist and are non-empty; PREFIX is the
#    scene's name (frames are <PREFIX>_<step>.<ext>, default "small").
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

if(NOT DEFINED FORMATS)
  set(FORMATS vtk lammps xyz csv)
endif()
if(NOT DEFINED PREFIX)
  set(PREFIX small)
endif()
separate_arguments(FORMATS)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run(${VIPER} run ${SCENE} --steps 60 --quiet --checkpoint ${WORK}/straight.ckp)
run(${VIPER} run ${SCENE} --steps 30 --quiet --checkpoint ${WORK}/half.ckp)
run(${VIPER} run ${SCENE} --steps 30 --quiet --restart ${WORK}/half.ckp
    --checkpoint ${WORK}/resumed.ckp)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/straight.ckp ${WORK}/resumed.ckp
                RESULT_VARIABLE different)
if(different)
  message(FATAL_ERROR "a run restarted from a checkpoint differs from the uninterrupted run")
endif()

foreach(format ${FORMATS})
  run(${VIPER} run ${SCENE} --steps 20 --quiet --out ${WORK}/${format} --format ${format} --every 10)
  file(GLOB frames ${WORK}/${format}/${PREFIX}_*)
  list(LENGTH frames count)
  if(count LESS 3)
    message(FATAL_ERROR "${format}: expected frames at steps 0, 10, 20, found: ${frames}")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/vtk/${PREFIX}.pvd)
  message(FATAL_ERROR "vtk: no .pvd collection for ParaView")
endif()

# A truncated checkpoint is refused with a message.
file(WRITE ${WORK}/truncated.ckp "VIPERCKP")
execute_process(COMMAND ${VIPER} run ${SCENE} --steps 1 --restart ${WORK}/truncated.ckp
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "truncated.ckp")
  message(FATAL_ERROR "a truncated checkpoint was not refused clearly: ${err}")
endif()
