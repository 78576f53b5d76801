# Script mode: nothing silently wrong at run time (docs/sph.md, "Guards"). The small SPH scene
# with dt = 1 s, some 10^4 times its limits:
# 1. for 5 steps (still finite, |v| ~ 1e37 m/s): the run completes, keeps its frames and
#    checkpoint, and exits non-zero saying its checks found dt over a limit (the last steps are
#    measured at the end of a run, although the measuring checks come every 10 steps);
# 2. for 20 steps, a csv frame every step and a checkpoint at the end: the run stops at the step
#    its state turns non-finite, exits non-zero naming the particle, and no frame holds a
#    non-finite value. The state at the failure goes to <checkpoint>.failed only, and a restart
#    refuses it, naming the attribute and element.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SPH_SCENE} scene)
string(REPLACE "\"sph\": {" "\"sph\": {\"parameters\": {\"dt\": 1}, " changed "${scene}")
if(changed STREQUAL scene)
  message(FATAL_ERROR "the scene's dt was not set")
endif()
file(WRITE ${WORK}/dt_1.json "${changed}")

execute_process(COMMAND ${VIPER} run ${WORK}/dt_1.json --steps 5 --every 5 --format csv
                        --out ${WORK}/over --checkpoint ${WORK}/over.ckp
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "viper: error: SPH: 1 of 1 checks found the time step dt = 1.000000 s above a stability limit")
  message(FATAL_ERROR "a run over the time-step limits did not exit non-zero clearly (${status}): ${out}${err}")
endif()
if(NOT out MATCHES "summary after step 5.*1 of 1 checks over a limit" OR NOT EXISTS ${WORK}/over.ckp
   OR NOT EXISTS ${WORK}/over/small_sph_00000005.csv)
  message(FATAL_ERROR "a run over the limits must still keep its summary, frames and checkpoint: ${out}")
endif()

execute_process(COMMAND ${VIPER} run ${WORK}/dt_1.json --steps 20 --quiet --every 1 --format csv
                        --out ${WORK}/frames --checkpoint ${WORK}/broken.ckp
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "viper: error: control sequence step 'check': SPH: particle [0-9]+ of group 'fluid' has a non-finite position, velocity or force after step [0-9]+")
  message(FATAL_ERROR "a run going non-finite did not fail clearly (${status}): ${err}")
endif()
file(GLOB frames ${WORK}/frames/*.csv)
if(NOT frames)
  message(FATAL_ERROR "not even the initial frame was written")
endif()
foreach(frame ${frames})
  file(READ ${frame} content)
  string(TOLOWER "${content}" content)
  if(content MATCHES "nan|inf")
    message(FATAL_ERROR "${frame} holds a non-finite value")
  endif()
endforeach()
if(EXISTS ${WORK}/broken.ckp OR NOT EXISTS ${WORK}/broken.ckp.failed)
  message(FATAL_ERROR "the broken state must go to broken.ckp.failed only")
endif()
execute_process(COMMAND ${VIPER} run ${WORK}/dt_1.json --steps 1 --quiet
                        --restart ${WORK}/broken.ckp.failed
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "broken.ckp.failed: data set '[^']+', group 'fluid', attribute '[a-z_]+', element [0-9]+: must be finite")
  message(FATAL_ERROR "a checkpoint of a broken state was not refused clearly (${status}): ${err}")
endif()
