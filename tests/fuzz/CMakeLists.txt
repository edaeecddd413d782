# Fuzz targets of the readers of outside input. In the ordinary build each is a replay program and a
# test that runs it on its seed corpus (tests/fuzz/seeds/<target>, plus the shipped scenes and the
# malformed ones for the scene reader). With -DKOLSKY_FUZZ=ON (clang; tests/fuzz/run.sh) they are
# libFuzzer programs.
set(kolsky_fuzz_targets scene sphere_csv label_image lab_csv)
set(seeds_scene ${CMAKE_SOURCE_DIR}/cases ${CMAKE_SOURCE_DIR}/tests/malformed)
foreach(target IN LISTS kolsky_fuzz_targets)
  add_executable(kolsky_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(kolsky_fuzz_${target} PRIVATE kolsky_loadings)
  if(KOLSKY_FUZZ)
    target_link_options(kolsky_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(kolsky_fuzz_${target} PRIVATE replay_main.cpp)
    add_test(NAME "the fuzz seeds of the ${target} reader replay without a finding"
             COMMAND kolsky_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target} ${seeds_${target}})
    set_tests_properties("the fuzz seeds of the ${target} reader replay without a finding" PROPERTIES LABELS "fuzz;input;fast" TIMEOUT ${KOLSKY_TEST_TIMEOUT_S})
  endif()
endforeach()
