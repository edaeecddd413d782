# The DEM engine. Nothing here includes compression/, shpb/ or analysis/.
add_library(kolsky_engine
  interface_table.cpp
  pipeline.cpp
  simulation.cpp
  clump_mass.cpp
  rigid_clumps.cpp
  label_image.cpp
  image_mesostructure.cpp
  snapshot.cpp
  packing.cpp
  scene_reader.cpp
  run_file.cpp
  run_file_reader.cpp
  series_recorder.cpp
  scene.cpp
  sphere_csv.cpp
  grading.cpp
  inclusion.cpp
  mesostructure.cpp
  specimen.cpp
)
target_include_directories(kolsky_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(tomlplusplus REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PNG REQUIRED)
target_include_directories(kolsky_engine PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(kolsky_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES} PRIVATE PNG::PNG tomlplusplus::tomlplusplus)
target_compile_definitions(kolsky_engine PUBLIC ${HDF5_C_DEFINITIONS})
