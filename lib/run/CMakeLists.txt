add_library(kolsky_run engine_scene.cpp snapshot.cpp)
target_link_libraries(kolsky_run PUBLIC kolsky_specimen kolsky_engine kolsky_io)
