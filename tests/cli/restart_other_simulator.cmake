# Script mode: a checkpoint restarts only a run of the simulator that wrote it. A DEM checkpoint
# given to an SPH scene, and an SPH checkpoint given to a DEM scene, are refused with a message
# naming the file and both simulators (nothing is simulated).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(pair "${DEM_SCENE};dem" "${SPH_SCENE};sph")
  list(GET pair 0 scene)
  list(GET pair 1 name)
  execute_process(COMMAND ${VIPER} run ${scene} --steps 2 --quiet --checkpoint ${WORK}/${name}.ckp
                  RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "writing the ${name} checkpoint failed: ${err}")
  endif()
endforeach()
foreach(case "${SPH_SCENE};dem;sph" "${DEM_SCENE};sph;dem")
  list(GET case 0 scene)
  list(GET case 1 written)
  list(GET case 2 wanted)
  execute_process(COMMAND ${VIPER} run ${scene} --steps 1 --quiet --restart ${WORK}/${written}.ckp
                  RESULT_VARIABLE status ERROR_VARIABLE err)
  if(status EQUAL 0 OR NOT err MATCHES "${written}.ckp: a checkpoint of a '${written}' run, not of this '${wanted}' scene")
    message(FATAL_ERROR "a ${written} checkpoint restarting a ${wanted} scene was not refused clearly (${status}): ${err}")
  endif()
endforeach()
