# libcompute: the host runtime (layer 2, runtime/) and the simulators (layer 4, simulators/),
# kept in separate folders and targets so includes only point down; the `viper` command (cli/)
# sits on top.
add_subdirectory(runtime)
add_subdirectory(simulators)
add_subdirectory(steering)
add_subdirectory(cli)
