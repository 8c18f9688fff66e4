# Fuzz targets for the scenario parser (README "Fuzzing"). Each target's source defines
# LLVMFuzzerTestOneInput and is built twice:
#   tst_fuzz_replay_NAME  with the normal compiler and ReplayMain.cpp: CTest fuzz_replay_NAME feeds
#                         it the checked-in corpus/NAME/ on every run, so every seed and every
#                         reproducer stays a regression test;
#   fuzz_NAME             with MSTS_FUZZ=ON (clang): the libFuzzer binary, for real fuzzing.
set(MSTS_PAPER_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/paper-2010.msts.json)

# name: corpus folder and target suffix; source: the file defining LLVMFuzzerTestOneInput;
# ARGN: further folders to replay (the live scenarios/, so a new example scenario is covered too).
function(msts_fuzz_target name source)
  add_executable(tst_fuzz_replay_${name} ReplayMain.cpp ${source} RoundTrip.h)
  target_link_libraries(tst_fuzz_replay_${name} PRIVATE msts_scenario msts_policy msts_warnings)
  target_compile_definitions(tst_fuzz_replay_${name} PRIVATE MSTS_PAPER_SCENARIO="${MSTS_PAPER_SCENARIO}")
  add_test(NAME fuzz_replay_${name}
           COMMAND tst_fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${ARGN})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 600)

  if(MSTS_FUZZ)
    add_executable(fuzz_${name} ${source} RoundTrip.h)
    target_link_libraries(fuzz_${name} PRIVATE msts_scenario msts_policy msts_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE MSTS_PAPER_SCENARIO="${MSTS_PAPER_SCENARIO}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

msts_fuzz_target(scenario ScenarioParserFuzz.cpp ${PROJECT_SOURCE_DIR}/scenarios)
msts_fuzz_target(set SetOverridesFuzz.cpp)
