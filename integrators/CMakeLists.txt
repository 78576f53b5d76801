# viper::integrators — host drivers of the time integrators and their CPU references (layer 3).
viper_add_library(viper_integrators EXPORT_NAME integrators
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR} PUBLIC_LIBS viper::compute)
