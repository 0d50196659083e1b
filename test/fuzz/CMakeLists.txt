# libFuzzer harnesses of the core (scripts/fuzz.sh builds them with clang and runs them; see
# docs/reliability.md). The core is compiled with -fsanitize=fuzzer-no-link,address,undefined
# through CMAKE_CXX_FLAGS; the harnesses add libFuzzer's main.
foreach(harness fuzz_sequence_reader fuzz_config_loader fuzz_tracker_step)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} ogr3mot_core)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
