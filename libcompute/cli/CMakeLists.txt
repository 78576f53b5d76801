# The `viper` command (layer 5: on top of everything; nothing includes it).
find_package(CLI11 REQUIRED)
add_executable(viper main.cpp info_command.cpp run_command.cpp)
target_link_libraries(viper PRIVATE viper::simulators CLI11::CLI11)
viper_set_warnings(viper)
install(TARGETS viper EXPORT viperTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
