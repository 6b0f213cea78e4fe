# glossa_biomech: the FEM tongue in its vocal tract (Payan & Perrier 1997, Perrier et al.
# 2003, Buchaillard et al. 2009). Never includes acoustics/ (see docs/architecture.md).
add_library(glossa_biomech
  Mesh.cpp
  Material.cpp
  Hyperelastic.cpp
  FemBody.cpp
  StaticSolver.cpp
  TongueModel.cpp
  TongueForces.cpp
  TongueDynamics.cpp
  TongueSurface.cpp
  SurfaceCurve.cpp
  WallContact.cpp
  TongueSimulation.cpp
  TongueModes.cpp
  Trajectory_to_Movements.cpp
  TongueFrames_csv.cpp
  LandmarkTracks_csv.cpp
)
target_include_directories(glossa_biomech PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glossa_biomech PUBLIC glossa_core Eigen3::Eigen PRIVATE glossa_warnings nlohmann_json::nlohmann_json
  SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial KLU::KLU)
# The source-tree copy of the data, for a program run from the build tree (core/glossa/DataFiles.h).
target_compile_definitions(glossa_biomech PRIVATE GLOSSA_BIOMECH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
install(FILES data/tongue2d.json DESTINATION share/glossa)
