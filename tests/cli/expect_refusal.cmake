# Script mode: `viper ARGUMENTS` (a space-separated string) is refused the way a user should see
# it: a non-zero exit status (not a signal, so never std::terminate), stderr matching EXPECTED,
# and no step run before the refusal. LAUNCHER (optional) runs viper, e.g. under Xvfb;
# NOT_CREATED (optional) is a path the refused command must not have created.
separate_arguments(arguments UNIX_COMMAND "${ARGUMENTS}")
execute_process(COMMAND ${LAUNCHER} ${VIPER} ${arguments} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
set(ran "viper ${ARGUMENTS}\n--- exit status: ${status}\n--- stdout:\n${out}--- stderr:\n${err}")
if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "ended by a signal, not with an exit status: ${ran}")
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "accepted, expected a refusal matching '${EXPECTED}': ${ran}")
endif()
if(NOT err MATCHES "${EXPECTED}")
  message(FATAL_ERROR "refused, but not with a message matching '${EXPECTED}': ${ran}")
endif()
if(err MATCHES "(^|\n|\r)step [0-9]+/" OR out MATCHES "summary after step")
  message(FATAL_ERROR "steps ran before the refusal: ${ran}")
endif()
if(DEFINED NOT_CREATED AND EXISTS "${NOT_CREATED}")
  message(FATAL_ERROR "the refused command created ${NOT_CREATED}: ${ran}")
endif()
