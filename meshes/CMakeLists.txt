find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)

add_library(swivel_meshes
  mesh.cpp
  primitives.cpp
  mesh_import.cpp
  urdf.cpp
  robot_visual.cpp
  builtin_iiwa.cpp
  sdf_mesher.cpp
)
target_include_directories(swivel_meshes PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swivel_meshes PUBLIC swivel_analysis PRIVATE assimp::assimp tinyxml2::tinyxml2)
