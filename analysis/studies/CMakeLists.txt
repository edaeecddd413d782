# Many runs of scenes: sweeps (one machine or MPI ranks), accuracy studies, calibration. Each run is a
# `kolsky run` process of the case pool; the results are read back from the run files.
add_library(kolsky_studies sweep_plan.cpp case_pool.cpp sweep_command.cpp study_run.cpp accuracy_study.cpp
                           study_results.cpp study_command.cpp calibration.cpp calibrate_command.cpp)
target_include_directories(kolsky_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(kolsky_studies PRIVATE KOLSKY_STUDY_SCRIPT="${CMAKE_SOURCE_DIR}/analysis/report/kolsky_study.py"
                                                  KOLSKY_GROUPS_SCRIPT="${CMAKE_SOURCE_DIR}/analysis/report/sweep_groups_figure.py")
target_link_libraries(kolsky_studies PUBLIC kolsky_analysis)
