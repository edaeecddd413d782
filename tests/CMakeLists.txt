include(Catch)
add_executable(kolsky_tests
  main.cpp
  test_contact_law.cpp
  test_collision.cpp
  test_wall_friction.cpp
  test_energy_ledger.cpp
  test_reproducibility.cpp
  test_stability.cpp
  test_scene_errors.cpp
  test_output.cpp
  test_pipeline.cpp
)
target_link_libraries(kolsky_tests PRIVATE kolsky_app Catch2::Catch2)
target_compile_definitions(kolsky_tests PRIVATE KOLSKY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               KOLSKY_BINARY="$<TARGET_FILE:kolsky>")
add_dependencies(kolsky_tests kolsky)
catch_discover_tests(kolsky_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
