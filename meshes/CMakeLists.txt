find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(meshoptimizer REQUIRED)

add_library(swivel_meshes
  mesh.cpp
  primitives.cpp
  mesh_import.cpp
  mesh_simplify.cpp
  urdf.cpp
  robot_visual.cpp
  tool_visual.cpp
  builtin_iiwa.cpp
  sdf_mesher.cpp
)
target_link_libraries(swivel_meshes PUBLIC swivel_kinematics PRIVATE swivel_io assimp::assimp tinyxml2::tinyxml2 meshoptimizer::meshoptimizer)
swivel_export(swivel_meshes meshes)
add_subdirectory(collision)
