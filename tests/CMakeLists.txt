include(Catch)
add_executable(kolsky_tests
  main.cpp
  test_contact_law.cpp
  test_collision.cpp
  test_wall_friction.cpp
  test_energy_ledger.cpp
)
target_link_libraries(kolsky_tests PRIVATE kolsky_app Catch2::Catch2)
target_compile_definitions(kolsky_tests PRIVATE KOLSKY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(kolsky_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
