# Script mode: `viper view --speech-file` hears a spoken command and applies it.
# espeak-ng says "select all spheres" into a 16 kHz WAV (the voice the speech tests use), the
# viewer runs headless on the small scene with that file as its speech input and records the
# commands it applied; the log must hold the selection.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND sh -c "espeak-ng -v en-us+klatt3 -s 160 --stdout 'select all spheres' | sox -R -t wav - -r 16000 -c 1 -b 16 ${WORK}/select.wav"
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "espeak-ng or sox failed (apt-get install espeak-ng sox): ${err}")
endif()
execute_process(COMMAND ${XVFB} ${VIPER} view ${SCENE} --frames 40 --size 160x90 --paused
                        --speech-file ${WORK}/select.wav --record ${WORK}/log.jsonl
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "viper view failed (${status}):\n${out}${err}")
endif()
file(READ ${WORK}/log.jsonl log)
if(NOT log MATCHES "\"select\":")
  message(FATAL_ERROR "the spoken selection was not applied:\n${log}\n${err}")
endif()
