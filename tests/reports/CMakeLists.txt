# The chart library alone, then the report (which runs `swivel report`).
swivel_module_tests(charts LIBS swivel_charts SOURCES test_charts.cpp)
swivel_module_tests(reports LIBS swivel_reports nlohmann_json::nlohmann_json SOURCES test_charts_snapshots.cpp test_report.cpp test_report_clearance.cpp)
target_compile_definitions(swivel_tests_reports PRIVATE SWIVEL_BINARY="$<TARGET_FILE:swivel>")
add_dependencies(swivel_tests_reports swivel)
