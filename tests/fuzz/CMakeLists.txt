# The scene loader's fuzz property (tests/fuzz/scene_fuzz.cc). Always: a replay of the seed
# corpus and of the regressions the fuzzer found. With TOWSIM_FUZZ and clang: the libFuzzer
# target towsim_scene_fuzz (scripts/fuzz.sh).
add_library(towsim_scene_fuzz_property STATIC scene_fuzz.cc)
target_link_libraries(towsim_scene_fuzz_property PUBLIC towsim::sim PRIVATE towsim_warnings)

add_executable(towsim_scene_fuzz_replay replay_main.cc)
target_link_libraries(towsim_scene_fuzz_replay PRIVATE towsim_scene_fuzz_property towsim_warnings)
add_test(NAME scene_fuzz_replay
         COMMAND towsim_scene_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

if(TOWSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TOWSIM_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ...")
  endif()
  add_executable(towsim_scene_fuzz fuzz_main.cc)
  target_compile_options(towsim_scene_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(towsim_scene_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(towsim_scene_fuzz PRIVATE towsim_scene_fuzz_property)
endif()
