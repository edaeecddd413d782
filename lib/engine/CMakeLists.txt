add_library(kolsky_engine
  interface_table.cpp
  pipeline.cpp
  clump_mass.cpp
  rigid_clumps.cpp
  simulation.cpp
  simulation_state.cpp
  neighbours.cpp
  time_step.cpp
  contact_forces.cpp
  wall_contacts.cpp
  integration.cpp
  energy_sampling.cpp
  rank_halo.cpp
)
target_include_directories(kolsky_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kolsky_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
