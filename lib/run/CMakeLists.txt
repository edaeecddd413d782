configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.hpp @ONLY)
add_library(kolsky_run
  engine_scene.cpp
  snapshot.cpp
  reinforcement_record.cpp
  loading_registry.cpp
  scene_run.cpp
  checkpoint.cpp
  output_lock.cpp
  run.cpp
  run_output.cpp
  run_summary.cpp
  mesostructure_command.cpp
  specimen_export.cpp
  specimen_command.cpp
)
target_include_directories(kolsky_run PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/..)  # the generated run/version.hpp
target_link_libraries(kolsky_run PUBLIC kolsky_specimen kolsky_engine kolsky_parallel kolsky_io)
