# libFuzzer targets for every reader of outside input (docs/building.md, "Fuzzing"). Built by
# the `fuzz` preset only: clang, -fsanitize=fuzzer,address,undefined, in build/fuzz.
#
# Only the sources the readers link against are compiled, in two libraries:
#   viper_fuzz_readers  the readers and the data model they fill, instrumented (coverage for
#                       libFuzzer, ASan, UBSan) at -O1;
#   viper_fuzz_support  what the readers ask only for names (the simulators' programs, the broad
#                       phase methods) and so link against: plain -O0, which keeps this build
#                       small.
# A new reader whose sources live elsewhere adds them to viper_fuzz_readers, then one
# viper_add_fuzzer() line (below).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): configure with the fuzz preset")
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The viewer's script reader calls no GL or GLFW function; some headers it needs are theirs.
find_package(glm REQUIRED)
find_path(GLFW_INCLUDE_DIR GLFW/glfw3.h REQUIRED)

set(sim ${PROJECT_SOURCE_DIR}/libcompute/simulators)
set(runtime ${PROJECT_SOURCE_DIR}/libcompute/runtime)
file(GLOB scene_sources CONFIGURE_DEPENDS ${sim}/scene/*.cpp)
file(GLOB data_sources CONFIGURE_DEPENDS ${runtime}/data/*.cpp)
file(GLOB steering_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libcompute/steering/*.cpp)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer)

add_library(viper_fuzz_readers STATIC
  ${scene_sources} ${data_sources} ${steering_sources}
  ${sim}/dem/dem_scene.cpp ${sim}/dem/dem_data.cpp ${sim}/dem/dem_analytic.cpp
  ${sim}/dem/from_file_generator.cpp
  ${sim}/sph/sph_scene.cpp ${sim}/sph/sph_scenes.cpp ${sim}/sph/sph_data.cpp
  ${sim}/particle/moving_boundary.cpp
  ${sim}/labsphere/labsphere_scene.cpp ${sim}/labsphere/labsphere_data.cpp
  ${sim}/output/checkpoint.cpp ${sim}/output/atomic_file.cpp
  ${sim}/output/frame_writer.cpp ${sim}/output/vtk.cpp ${sim}/output/text_formats.cpp
  ${PROJECT_SOURCE_DIR}/libcompute/steering/speech/wav.cpp
  ${PROJECT_SOURCE_DIR}/viewer/script_input.cpp ${PROJECT_SOURCE_DIR}/viewer/input_actions.cpp)
target_compile_options(viper_fuzz_readers PUBLIC ${sanitizers}
                       PRIVATE -fsanitize=fuzzer-no-link -O1)
# The key bindings (input_actions.cpp) read the effect names of render_settings.hpp (glm types)
# and GLFW's key codes, with the definition viper_viewer compiles glm with.
target_link_libraries(viper_fuzz_readers PRIVATE glm::glm)
target_include_directories(viper_fuzz_readers SYSTEM PRIVATE ${GLFW_INCLUDE_DIR})
set_source_files_properties(${PROJECT_SOURCE_DIR}/viewer/input_actions.cpp PROPERTIES
                            COMPILE_DEFINITIONS GLM_FORCE_CXX17)

file(GLOB opencl_sources CONFIGURE_DEPENDS ${runtime}/opencl/*.cpp)
file(GLOB simulator_sources CONFIGURE_DEPENDS ${runtime}/simulator/*.cpp)
file(GLOB broadphase_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/broadphase/*.cpp)
list(FILTER opencl_sources EXCLUDE REGEX "/self_check\\.cpp$")
list(FILTER broadphase_sources EXCLUDE REGEX "_reference\\.cpp$")
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernel_sources.cpp)
viper_embed_kernels(OUTPUT ${embedded} ROOT ${VIPER_KERNEL_ROOT} SOURCES ${VIPER_KERNEL_FILES})
add_library(viper_fuzz_support STATIC
  ${opencl_sources} ${simulator_sources} ${broadphase_sources} ${embedded}
  ${PROJECT_SOURCE_DIR}/integrators/velocity_verlet.cpp
  ${sim}/particle/particle_simulator.cpp
  ${sim}/dem/dem_simulator.cpp ${sim}/dem/dem_fast_step.cpp
  ${sim}/sph/sph_simulator.cpp ${sim}/sph/sph_fast_step.cpp
  ${sim}/labsphere/labsphere.cpp)
target_compile_options(viper_fuzz_support PRIVATE -O0 -g0)
target_compile_definitions(viper_fuzz_support PRIVATE CL_HPP_TARGET_OPENCL_VERSION=120
                           CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)

foreach(library viper_fuzz_readers viper_fuzz_support)
  target_compile_definitions(${library} PUBLIC CL_TARGET_OPENCL_VERSION=120)
  target_include_directories(${library} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${library} PUBLIC OpenCL::OpenCL Threads::Threads
                        nlohmann_json::nlohmann_json Eigen3::Eigen)
endforeach()
# The two call each other (readers ask for program names; simulators build data sets); the
# support library links the readers without taking their sanitizer flags.
target_link_libraries(viper_fuzz_readers PUBLIC viper_fuzz_support)
target_link_libraries(viper_fuzz_support PUBLIC $<LINK_ONLY:viper_fuzz_readers>)

add_custom_target(fuzzers)
set(VIPER_FUZZ_SECONDS 30 CACHE STRING
    "Seconds each fuzzer runs in its test (libFuzzer -max_total_time)")

# viper_add_fuzzer(<name> <harness.cpp> <corpus_dir> [DICT <file>] [SEEDS <fixture>]
#                  [SECONDS <n>])
#
# Builds bin/fuzz_<name> (libFuzzer's main, ASan, UBSan) and adds the test fuzz.<name>: a run of
# SECONDS (default VIPER_FUZZ_SECONDS) on seed 1 from the seeds in <corpus_dir>, failing on any
# finding (run_fuzzer.cmake). New inputs go to build/fuzz/corpus/<name>, findings to
# build/fuzz/findings/. SEEDS names a test fixture that writes <corpus_dir> first.
function(viper_add_fuzzer name harness corpus_dir)
  cmake_parse_arguments(ARG "" "DICT;SEEDS;SECONDS" "" ${ARGN})
  if(NOT ARG_SECONDS)
    set(ARG_SECONDS ${VIPER_FUZZ_SECONDS})
  endif()
  set(target fuzz_${name})
  add_executable(${target} ${harness})
  target_link_libraries(${target} PRIVATE viper_fuzz_readers)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${sanitizers})
  viper_set_warnings(${target})
  add_dependencies(fuzzers ${target})
  set(options -seed=1 -max_total_time=${ARG_SECONDS} -timeout=10 -print_final_stats=1)
  if(ARG_DICT)
    list(APPEND options -dict=${ARG_DICT})
  endif()
  string(REPLACE ";" "|" options_arg "${options}")
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSEEDS=${corpus_dir}
                   -DCORPUS=${CMAKE_BINARY_DIR}/corpus/${name}
                   -DFINDINGS=${CMAKE_BINARY_DIR}/findings "-DOPTIONS=${options_arg}"
                   -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_fuzzer.cmake)
  if(ARG_SEEDS)
    set_tests_properties(fuzz.${name} PROPERTIES FIXTURES_REQUIRED ${ARG_SEEDS})
  endif()
endfunction()

viper_add_fuzzer(scene scene_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene
                 DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/scene.dict)

# Checkpoint seeds are written by serialize_checkpoint at test time, so they follow the format.
add_executable(fuzz_checkpoint_seeds checkpoint_seeds.cpp)
target_link_libraries(fuzz_checkpoint_seeds PRIVATE viper_fuzz_readers)
target_link_options(fuzz_checkpoint_seeds PRIVATE ${sanitizers})
viper_set_warnings(fuzz_checkpoint_seeds)
add_dependencies(fuzzers fuzz_checkpoint_seeds)
set(checkpoint_seeds ${CMAKE_BINARY_DIR}/seeds/checkpoint)
add_test(NAME fuzz.checkpoint_seeds
         COMMAND fuzz_checkpoint_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene ${checkpoint_seeds})
set_tests_properties(fuzz.checkpoint_seeds PROPERTIES FIXTURES_SETUP checkpoint_seeds)
viper_add_fuzzer(checkpoint checkpoint_fuzzer.cpp ${checkpoint_seeds}
                 DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/checkpoint.dict
                 SEEDS checkpoint_seeds)

# A small text parser: a short run is enough to cover it.
viper_add_fuzzer(pvd pvd_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corpus/pvd
                 DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/pvd.dict SECONDS 20)

# The from_file generator's reader of LAMMPS data and dump files, extended XYZ and CSV: the
# first byte of an input picks the format (particle_file_fuzzer.cpp).
viper_add_fuzzer(particle_files particle_file_fuzzer.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/particle_files SECONDS 30)

# The steering phrase parser and the command log of --replay: the first byte picks which
# (steering_fuzzer.cpp).
viper_add_fuzzer(steering steering_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corpus/steering SECONDS 30)

# The WAV reader of the speech inputs (wav.hpp, apart from PocketSphinx): a small binary parser.
viper_add_fuzzer(wav wav_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corpus/wav
                 DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/wav.dict SECONDS 30)

# The viewer's scripted input (viewer/script_input.hpp, `viper view --script`): JSON lines.
viper_add_fuzzer(viewer_script viewer_script_fuzzer.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/viewer_script
                 DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/viewer_script.dict SECONDS 30)
