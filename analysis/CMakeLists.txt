# Analysis of runs: uses lib/ types at most, never the other way round.
add_library(kolsky_analysis stress_strain.cpp dif_codes.cpp run_summary.cpp dif_table.cpp fragments.cpp fragment_input.cpp sweep_plan.cpp vtk_export.cpp study_run.cpp accuracy_study.cpp calibration.cpp)
target_include_directories(kolsky_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kolsky_analysis PUBLIC kolsky_run)
