configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.hpp @ONLY)
add_library(kolsky_app run_command.cpp scene_run.cpp mesostructure_command.cpp reduce_command.cpp design_command.cpp dif_command.cpp fragments_command.cpp report_command.cpp sweep_command.cpp case_pool.cpp study_command.cpp study_results.cpp calibrate_command.cpp export_command.cpp)
target_include_directories(kolsky_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(kolsky_app PRIVATE KOLSKY_REPORT_SCRIPT="${CMAKE_SOURCE_DIR}/analysis/report/kolsky_report.py"
                                               KOLSKY_STUDY_SCRIPT="${CMAKE_SOURCE_DIR}/analysis/report/kolsky_study.py")
target_link_libraries(kolsky_app PUBLIC kolsky_compression kolsky_shpb kolsky_analysis CLI11::CLI11)

add_executable(kolsky main.cpp)
target_link_libraries(kolsky PRIVATE kolsky_app)
# The program sits at build/kolsky.
set_target_properties(kolsky PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# MPI (OpenMPI from Debian) for sweeps across machines; without it `kolsky sweep` runs on one machine.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_compile_definitions(kolsky_app PRIVATE KOLSKY_WITH_MPI)
  target_link_libraries(kolsky_app PRIVATE MPI::MPI_C)
endif()
