# viper::broadphase — host drivers of the neighbour-search methods and their CPU references
# (layer 3: built on the runtime, knows no physics method).
viper_add_library(viper_broadphase EXPORT_NAME broadphase
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR} PUBLIC_LIBS viper::compute)
