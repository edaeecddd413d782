# The library under every loading and command, one CMake library per folder; each uses only the
# ones listed before it, and none uses a loading, analysis or the command line.
add_subdirectory(io)        # scene files, run files, series
add_subdirectory(engine)    # the DEM engine
add_subdirectory(parallel)  # the ranks of an MPI launch, for a run split over them
add_subdirectory(bars)      # 1D elastic bars (Hopkinson bars, strikers) and their gauges
add_subdirectory(specimen)  # packings, mesostructures, images, sphere lists
add_subdirectory(run)       # scene -> specimen -> loading -> simulation -> run file
