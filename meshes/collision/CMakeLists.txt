# swivel_collision (swivel::collision): environments, the arm's collision
# model and certified collision-free ψ arcs (issue 15; docs/collision.md).
# FCL 0.7 (Debian libfcl-dev) is used inside the .cpp files only.
find_package(fcl 0.7 REQUIRED)

add_library(swivel_collision
  environment.cpp
  environment_file.cpp
  collision_model.cpp
  collision_scene.cpp
  clearance.cpp
  motion_bound.cpp
  sphere_cover.cpp
  turning.cpp
  triangle_distance.cpp
  pose_share.cpp
  free_arcs.cpp
  study_environment.cpp
)
target_link_libraries(swivel_collision PUBLIC swivel_meshes swivel_studies PRIVATE swivel_io fcl yaml-cpp)
swivel_export(swivel_collision collision)
