# Script mode: a run that would exhaust memory (here a scene of 10^8 spheres, the most one
# generator makes, under a 400 MB address-space limit) ends with one message and exit status 1,
# not with std::terminate.
file(REMOVE_RECURSE ${WORK})
file(READ ${SCENE} scene)
string(REPLACE "\"count\": 300, \"max_tries\": 1000" "\"count\": 100000000, \"max_tries\": 1"
       scene "${scene}")
file(WRITE ${WORK}/huge.json "${scene}")
execute_process(COMMAND sh -c "ulimit -v 400000 && exec '${VIPER}' run '${WORK}/huge.json' --steps 1"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
# The scene loader estimates the memory before generating (docs/scene-format.md, "Limits") and
# refuses the count at its JSON path, against the address-space limit, before allocating.
set(expected "viper: error: [^\n]*huge\\.json: datasets\\[0\\]\\.groups\\[0\\]\\.generator\\.count: 100000000 spheres need about [^\n]* of host memory, more than the [^\n]* of the address-space limit \\(ulimit -v\\)")
if(NOT status EQUAL 1 OR NOT err MATCHES "${expected}")
  message(FATAL_ERROR "expected exit status 1 and '${expected}', got ${status}:\n${out}${err}")
endif()
