include(Catch)
add_executable(kolsky_tests
  main.cpp
  test_contact_law.cpp
  test_contact_conventions.cpp
  test_bond_import.cpp
  test_bond_values.cpp
  test_contact_batch.cpp
  test_damped_leapfrog.cpp
  test_collision.cpp
  test_wall_friction.cpp
  test_dog_bone.cpp
  test_glue.cpp
  test_roller.cpp
  test_energy_ledger.cpp
  test_reproducibility.cpp
  test_stability.cpp
  test_time_step.cpp
  test_scene_errors.cpp
  test_output.cpp
  test_checkpoint.cpp
  test_pipeline.cpp
  test_neighbours.cpp
  test_skin_rule.cpp
  test_sphere_csv.cpp
  test_specimen_export.cpp
  test_packing.cpp
  test_platen.cpp
  test_mesostructure.cpp
  test_concrete.cpp
  test_rigid_clumps.cpp
  test_label_image.cpp
  test_compression_study.cpp
  test_elastic_bar.cpp
  test_shpb.cpp
  test_dispersion.cpp test_viscoelastic_bar.cpp
  test_dif_codes.cpp
  test_dif_table.cpp
  test_fragments.cpp
  test_report.cpp
  test_sweep.cpp
  test_vtk_export.cpp
  test_study.cpp
  test_calibrate.cpp
  test_brazilian.cpp
  test_disc_stress.cpp
  test_shpb_brazilian.cpp
  test_lab_reduction.cpp
  test_nscb.cpp
  test_spall.cpp
  test_bending.cpp
  test_size_effect.cpp
  test_reinforcement.cpp
  test_round_bar.cpp
  test_yielding_bond.cpp
  test_loading_registry.cpp
  test_bad_input.cpp
  test_split_run.cpp
)
find_package(PNG REQUIRED)
target_link_libraries(kolsky_tests PRIVATE kolsky_loadings kolsky_studies Catch2::Catch2 PNG::PNG)
target_compile_definitions(kolsky_tests PRIVATE KOLSKY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               KOLSKY_BINARY="$<TARGET_FILE:kolsky>")
add_dependencies(kolsky_tests kolsky)
# ctest -j2 runs two test processes on two cores: one OpenMP thread each, passive waiting, so they
# do not spin against each other (tests that need two threads set them explicitly); that environment
# is set with the labels (tests/label_tests.cmake), as the discovery flattens a list-valued property.
# --warn NoTests: a test whose name ctest mangled (a ';' splits it) matches nothing and must fail,
# not pass empty.
# TIMEOUT: a test that hangs (ranks of a split run waiting on each other) fails by its name after
# 10 minutes, well inside CI's 90; the slowest passing test takes about 130 s on a CI machine.
set(KOLSKY_TEST_TIMEOUT_S 600)
catch_discover_tests(kolsky_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} EXTRA_ARGS --warn NoTests
                     PROPERTIES TIMEOUT ${KOLSKY_TEST_TIMEOUT_S})
# ctest labels from the Catch tags and the environment (tests/label_tests.cmake), read after the
# discovery above.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/label_tests_include.cmake
     CONTENT "set(KOLSKY_TESTS \"$<TARGET_FILE:kolsky_tests>\")\ninclude(\"${CMAKE_CURRENT_SOURCE_DIR}/label_tests.cmake\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/label_tests_include.cmake)
add_subdirectory(fuzz)
# The Python package (python/): its tests run the build's package with the Python it was built for.
if(TARGET _kolsky)
  add_test(NAME "the Python package runs the quick start as the program does, reads its run files, stops on Ctrl-C and draws the DIF example"
           COMMAND ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_package.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:kolsky>
                   ${CMAKE_BINARY_DIR}/python-tests)
  set_tests_properties("the Python package runs the quick start as the program does, reads its run files, stops on Ctrl-C and draws the DIF example"
                       PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OMP_NUM_THREADS=1" LABELS "python"
                                  TIMEOUT ${KOLSKY_TEST_TIMEOUT_S})
  add_test(NAME "the Python package installs into a prefix's user site and imports from there, with the program for sweeps"
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/python-install
                   -DPYTHON=${PYTHON_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/python/install_test.cmake)
  set_tests_properties("the Python package installs into a prefix's user site and imports from there, with the program for sweeps"
                       PROPERTIES LABELS "python" TIMEOUT ${KOLSKY_TEST_TIMEOUT_S})
endif()
