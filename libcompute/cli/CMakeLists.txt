# The `viper` command (layer 5: on top of everything; nothing includes it). Its compute
# subcommands (run, info) are here; viewer/CMakeLists.txt adds the ones that need a screen
# (view) to the same executable. Subcommands register themselves (subcommands.hpp), so their
# sources are compiled into the executable, not into a library the linker could drop them from.
find_package(CLI11 REQUIRED)
add_executable(viper main.cpp subcommands.cpp option_checks.cpp simulation.cpp summaries.cpp
                     info_command.cpp run_command.cpp batch_steering.cpp)
target_link_libraries(viper PRIVATE viper::simulators viper::steering CLI11::CLI11)
viper_set_warnings(viper)
install(TARGETS viper EXPORT viper-simulators-targets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
