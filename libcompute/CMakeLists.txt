# libcompute: the host runtime (layer 2, runtime/) and, later, the simulators (layer 4,
# simulators/), kept in separate folders and targets so includes only point down.
add_subdirectory(runtime)
add_subdirectory(cli)
