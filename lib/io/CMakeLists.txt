add_library(kolsky_io scene_reader.cpp run_file.cpp run_file_reader.cpp series_recorder.cpp)
target_include_directories(kolsky_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${HDF5_INCLUDE_DIRS})
target_compile_definitions(kolsky_io PUBLIC ${HDF5_C_DEFINITIONS})
target_link_libraries(kolsky_io PUBLIC ${HDF5_C_LIBRARIES} PRIVATE tomlplusplus::tomlplusplus)
