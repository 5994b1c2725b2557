# The protocol reader under libFuzzer (clang only): `protocol_fuzz` and the dictionary of the
# schema's keys it mutates with, generated from the schema table by `fuzz_dictionary`.
# scripts/fuzz.sh configures, builds and runs it (with AVS_SANITIZE: ASan + UBSan).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AVS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# Coverage feedback from the reader's own code (the engine's checks are exercised, not guided).
target_compile_options(avs_protocol PRIVATE -fsanitize=fuzzer-no-link)

add_executable(protocol_fuzz protocol_fuzz.cpp)
target_compile_options(protocol_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(protocol_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(protocol_fuzz PRIVATE avs_protocol)

add_executable(fuzz_dictionary fuzz_dictionary.cpp)
target_link_libraries(fuzz_dictionary PRIVATE avs_protocol)
