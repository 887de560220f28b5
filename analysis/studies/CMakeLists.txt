add_library(swivel_studies path.cpp feasibility.cpp metric.cpp path_analysis.cpp feasibility_map.cpp optimal_psi.cpp planner.cpp placement.cpp
  plan_clearance.cpp study_results.cpp shown_profile.cpp)
target_link_libraries(swivel_studies PUBLIC swivel_metrics)
swivel_export(swivel_studies studies)
