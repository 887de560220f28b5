add_library(swivel_analysis
  robot.cpp
  robot_file.cpp
  rotation.cpp
  kinematics.cpp
  ik.cpp
  configuration.cpp
  intervals.cpp
  arcs.cpp
  sweep.cpp
)
target_include_directories(swivel_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swivel_analysis PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_definitions(swivel_analysis PRIVATE SWIVEL_ASSET_DIR="${SWIVEL_ASSET_DIR}")
