# Script mode: a checkpoint records its scene (name, file, content hash) and restarts only that
# scene. A copy of the scene at another path restarts it (the content is the same); the scene
# with another dt under the same name is refused, naming both; --allow-other-scene runs it anyway
# and says so.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
file(READ ${SCENE} scene)
file(WRITE ${WORK}/copy.json "${scene}")
string(REPLACE "\"dt\": 1e-4" "\"dt\": 2e-4" other "${scene}")
if(other STREQUAL scene)
  message(FATAL_ERROR "the scene's dt was not found to change")
endif()
file(WRITE ${WORK}/other.json "${other}")

run(${VIPER} run ${SCENE} --steps 2 --quiet --checkpoint ${WORK}/small.ckp)
run(${VIPER} run ${WORK}/copy.json --steps 1 --quiet --restart ${WORK}/small.ckp)
if(err MATCHES "warning")
  message(FATAL_ERROR "the same scene at another path was warned about: ${err}")
endif()

execute_process(COMMAND ${VIPER} run ${WORK}/other.json --steps 1 --quiet
                        --restart ${WORK}/small.ckp
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "small.ckp: the checkpoint is of scene 'small' \\([^\n]*small_scene.json, content 0x[0-9a-f]+\\), not of this scene 'small' \\([^\n]*other.json, content 0x[0-9a-f]+\\); restart it with its own scene, or pass --allow-other-scene")
  message(FATAL_ERROR "a checkpoint of another scene was not refused clearly (${status}): ${err}")
endif()

run(${VIPER} run ${WORK}/other.json --steps 1 --quiet --restart ${WORK}/small.ckp
    --allow-other-scene)
if(NOT err MATCHES "warning: --restart [^\n]*small.ckp: the checkpoint is of scene 'small'.*\\(--allow-other-scene\\)")
  message(FATAL_ERROR "--allow-other-scene did not say what it allowed: ${err}")
endif()
