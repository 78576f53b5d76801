# Script mode: a steered `viper run` and its replay (docs/steering.md, "Record and replay").
# 1. A run steered by PHRASES on stdin ("at step N: ..." lines), recording its commands and
#    writing a checkpoint at the end (steered.ckp).
# 2. The same scene without steering (plain.ckp) must differ: the phrases changed the run.
# 3. --replay of the log (replayed.ckp) must equal steered.ckp byte for byte: same device,
#    same commands at the same steps (docs/dem.md, determinism).
# 4. The log holds one line per phrase (EXPECTED commands) and the printed reply of `print`.
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${VIPER} run ${SCENE} --steps ${STEPS} --quiet --steer
                        --record ${WORK}/log.jsonl --checkpoint ${WORK}/steered.ckp
                INPUT_FILE ${PHRASES} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR err MATCHES "steer: |not applied")
  message(FATAL_ERROR "the steered run failed or refused a phrase (${status}):\n${out}${err}")
endif()
if(NOT out MATCHES "${EXPECTED_REPLY}")
  message(FATAL_ERROR "the steered run did not print '${EXPECTED_REPLY}':\n${out}")
endif()
file(STRINGS ${WORK}/log.jsonl lines)
list(LENGTH lines count)
math(EXPR commands "${count} - 1")  # the header
if(NOT commands EQUAL EXPECTED)
  message(FATAL_ERROR "the log holds ${commands} commands, expected ${EXPECTED}:\n${lines}")
endif()

run(${VIPER} run ${SCENE} --steps ${STEPS} --quiet --checkpoint ${WORK}/plain.ckp)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/steered.ckp ${WORK}/plain.ckp
                RESULT_VARIABLE different)
if(NOT different)
  message(FATAL_ERROR "the steered run ended as the plain one: the phrases changed nothing")
endif()

run(${VIPER} run ${SCENE} --steps ${STEPS} --quiet --replay ${WORK}/log.jsonl
    --checkpoint ${WORK}/replayed.ckp)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/steered.ckp ${WORK}/replayed.ckp
                RESULT_VARIABLE different)
if(different)
  message(FATAL_ERROR "the replay differs from the steered run")
endif()
