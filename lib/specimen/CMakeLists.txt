find_package(PNG REQUIRED)
add_library(kolsky_specimen
  specimen_scene.cpp
  particle_budget.cpp
  specimen.cpp
  packing.cpp
  grading.cpp
  inclusion.cpp
  mesostructure.cpp
  label_image.cpp
  image_mesostructure.cpp
  sphere_csv.cpp
  bond_csv.cpp
  yade_text.cpp
  lammps_data.cpp
  run_file_specimen.cpp
  notch.cpp
  reinforcement.cpp
  disc_split.cpp
)
target_link_libraries(kolsky_specimen PUBLIC kolsky_engine kolsky_io PRIVATE PNG::PNG)
