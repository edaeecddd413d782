# Ranks of an MPI launch for a run split over them (OpenMPI from Debian; optional at build time:
# without it a launch on several ranks is refused).
add_library(kolsky_parallel mpi_ranks.cpp)
target_include_directories(kolsky_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kolsky_parallel PUBLIC kolsky_engine)
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_compile_definitions(kolsky_parallel PRIVATE KOLSKY_WITH_MPI)
  target_link_libraries(kolsky_parallel PRIVATE MPI::MPI_C)
endif()
