# viper::steering — the command language, the steering operations on the data model, the
# session that the viewer, `viper run --steer` and the bridge share, and record/replay (layer 4:
# built on the runtime only; it knows no physics method). Speech recognition (PocketSphinx) is
# its own target in speech/, so a library user who does not speak links nothing of it.
find_package(nlohmann_json 3 REQUIRED)
viper_add_library(viper_steering EXPORT_NAME steering
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_LIBS viper::compute
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
add_subdirectory(speech)
