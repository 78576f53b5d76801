# run_fuzzer.cmake — one bounded libFuzzer run, the test fuzz.<name> (fuzz/CMakeLists.txt).
#
#   cmake -DFUZZER=<exe> -DSEEDS=<dir> -DCORPUS=<dir> -DFINDINGS=<dir> -DOPTIONS=<a|b|...>
#         -P run_fuzzer.cmake
#
# Starts from an empty working corpus CORPUS (new inputs go there, the committed SEEDS stay as
# they are), so that a run on a fixed seed starts from the same state each time. Prints
# libFuzzer's final statistics and one summary line; fails on any finding, naming the saved
# input and the command that reproduces it.
foreach(var FUZZER SEEDS CORPUS FINDINGS OPTIONS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: ${var} is not set")
  endif()
endforeach()
string(REPLACE "|" ";" options "${OPTIONS}")
get_filename_component(name ${FUZZER} NAME)
file(REMOVE_RECURSE ${CORPUS})
file(MAKE_DIRECTORY ${CORPUS} ${FINDINGS})
file(GLOB old_findings ${FINDINGS}/${name}-*)
if(old_findings)
  file(REMOVE ${old_findings})
endif()

string(TIMESTAMP start "%s")
execute_process(
  COMMAND ${FUZZER} ${options} -artifact_prefix=${FINDINGS}/${name}- ${CORPUS} ${SEEDS}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")

string(REGEX MATCHALL "stat::[a-z_]+: *[0-9]+" stats "${output}")
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" _ "${output}")
set(executions "${CMAKE_MATCH_1}")
file(GLOB findings ${FINDINGS}/${name}-*)
if(NOT result EQUAL 0 OR findings)
  # libFuzzer's report without its progress lines ("#1234 NEW cov: ...", "NEW_FUNC ...").
  string(REGEX REPLACE "#[0-9]+\t[^\n]*\n" "" report "${output}")
  string(REGEX REPLACE "\tNEW_FUNC[^\n]*\n" "" report "${report}")
  message("${report}")
  set(reproduce)
  foreach(finding IN LISTS findings)
    string(APPEND reproduce "\n  ${FUZZER} ${finding}")
  endforeach()
  message(FATAL_ERROR "${name}: FINDING after ${seconds} s (exit code ${result}); the input "
                      "is saved, reproduce with:${reproduce}")
endif()
if(NOT executions)
  message("${output}")
  message(FATAL_ERROR "${name}: no statistics in libFuzzer's output")
endif()
foreach(stat IN LISTS stats)
  message("${name}: ${stat}")
endforeach()
message("${name}: ${executions} executions in ${seconds} s without a finding")
