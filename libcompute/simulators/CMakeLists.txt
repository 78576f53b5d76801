# viper::simulators — the particle simulators (DEM, SPH, LabSphere), the CPU references, scene
# files and outputs (layer 4: built on the runtime, the broad phase and the integrators).
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
viper_add_library(viper_simulators EXPORT_NAME simulators
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR}/dem ${CMAKE_CURRENT_SOURCE_DIR}/scene
          ${CMAKE_CURRENT_SOURCE_DIR}/output ${CMAKE_CURRENT_SOURCE_DIR}/sph
          ${CMAKE_CURRENT_SOURCE_DIR}/labsphere ${CMAKE_CURRENT_SOURCE_DIR}/particle
  PUBLIC_LIBS viper::compute viper::broadphase viper::integrators
              nlohmann_json::nlohmann_json Eigen3::Eigen)
