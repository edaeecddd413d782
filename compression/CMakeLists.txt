# Platen loading: uses lib/, never the other way round.
add_library(kolsky_compression platen.cpp brazilian_check.cpp)
target_include_directories(kolsky_compression PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kolsky_compression PUBLIC kolsky_run)
