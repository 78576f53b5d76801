# viper::speech — offline speech recognition of the command language with PocketSphinx
# (thesis §5.3, docs/speech.md): Debian libpocketsphinx-dev (with sphinxbase and sphinxad) and
# the pocketsphinx-en-us model. Its own target, so that only a front end that listens links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx)
find_package(Threads REQUIRED)
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which the package does not create; an
# imported target with a missing include directory fails the generate step, so only the
# directories that exist are used.
set(pocketsphinx_includes)
foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(IS_DIRECTORY ${dir})
    list(APPEND pocketsphinx_includes ${dir})
  endif()
endforeach()
viper_add_library(viper_speech EXPORT_NAME speech
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_LIBS Threads::Threads
  PRIVATE_LIBS ${POCKETSPHINX_LINK_LIBRARIES})
target_include_directories(viper_speech SYSTEM PRIVATE ${pocketsphinx_includes})
