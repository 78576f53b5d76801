# Script mode: one writer per output folder, and no litter from killed runs.
# 1. While another process holds the folder's lock (flock(1) here, holding it as a running viper
#    does, its pid written into the lock file), a run into that folder is refused before its
#    first step, naming that process and how to wait for it; it writes no frame.
# 2. Once the holder has ended, a run in the folder works, removes the temporaries that ended
#    processes left behind (a pid above Linux's largest pid_max, 2^22, is never running), keeps
#    those of running processes (pid 1 always runs) and other files, and leaves no lock behind.
file(REMOVE_RECURSE ${WORK})
set(frames ${WORK}/frames)
file(MAKE_DIRECTORY ${frames})

execute_process(
  COMMAND sh -c "echo $$ > '${frames}/.viper.lock' && exec flock '${frames}/.viper.lock' '${VIPER}' run '${SCENE}' --steps 10 --every 5 --out '${frames}'"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${frames}/.viper.lock holder)
string(STRIP "${holder}" holder)
if(status EQUAL 0 OR NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "a run into a locked folder was not refused (${status}):\n${out}${err}")
endif()
set(expected "viper: error: output folder '${frames}' is in use by process ${holder} \\(flock [^\n]*\\), which holds ${frames}/.viper.lock: two runs writing one folder would interleave their frames. wait for it to end \\(tail --pid=${holder} -f /dev/null\\) or write to another folder")
if(NOT err MATCHES "${expected}")
  message(FATAL_ERROR "the refusal does not name the holder ${holder}:\n${err}")
endif()
file(GLOB written ${frames}/small_*)
if(written)
  message(FATAL_ERROR "the refused run wrote ${written}")
endif()

foreach(file small_00000005.vtp.tmp-999999999 small_00000005.vtp.tmp-1 notes.txt)
  file(WRITE ${frames}/${file} "left behind")
endforeach()
foreach(file run.ckp.tmp-999999999 other.ckp.tmp-999999999)
  file(WRITE ${WORK}/${file} "left behind")
endforeach()
execute_process(COMMAND ${VIPER} run ${SCENE} --steps 10 --every 5 --out ${frames}
                        --checkpoint ${WORK}/run.ckp
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "a run into the folder its holder left failed (${status}):\n${out}${err}")
endif()
foreach(removed ${frames}/small_00000005.vtp.tmp-999999999 ${WORK}/run.ckp.tmp-999999999)
  if(EXISTS ${removed})
    message(FATAL_ERROR "${removed}, left by an ended process, was not removed")
  endif()
  if(NOT err MATCHES "removed ${removed} \\(left by a run that ended while writing it\\)")
    message(FATAL_ERROR "the removal of ${removed} was not reported:\n${err}")
  endif()
endforeach()
foreach(kept ${frames}/small_00000005.vtp.tmp-1 ${frames}/notes.txt ${WORK}/other.ckp.tmp-999999999)
  if(NOT EXISTS ${kept})
    message(FATAL_ERROR "${kept} was removed; only the temporaries of ended runs may be")
  endif()
endforeach()
foreach(frame small_00000000.vtp small_00000005.vtp small_00000010.vtp small.pvd)
  if(NOT EXISTS ${frames}/${frame})
    message(FATAL_ERROR "the run into the released folder did not write ${frame}")
  endif()
endforeach()
if(EXISTS ${frames}/.viper.lock)
  message(FATAL_ERROR "the run left its lock file behind")
endif()
