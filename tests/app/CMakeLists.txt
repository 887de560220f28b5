# The front ends: the swivel executable's commands (run as a user would),
# the GUI's state functions and its window under Xvfb.
swivel_module_tests(app LIBS swivel_gui_state swivel_reports nlohmann_json::nlohmann_json SOURCES
  test_cli.cpp test_cli_analysis.cpp test_study_cli.cpp test_render_cli.cpp test_robot_file_cli.cpp
  test_gui.cpp test_gui_window.cpp test_gui_update.cpp test_edge_cases.cpp test_determinism.cpp test_render_path_arcs.cpp
  test_kuka_e1.cpp test_path_file.cpp test_robot_urdf.cpp test_environment_cli.cpp)
target_link_libraries(swivel_tests_app PRIVATE yaml-cpp)  # test_path_file reads the ROS YAML back
target_compile_definitions(swivel_tests_app PRIVATE SWIVEL_BINARY="$<TARGET_FILE:swivel>")
add_dependencies(swivel_tests_app swivel)
