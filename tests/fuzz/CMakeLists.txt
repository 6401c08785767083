# libFuzzer targets (QUATKIT_FUZZ=ON, clang only): one executable per
# fuzz_<name>.cpp, built with -fsanitize=fuzzer,address,undefined, plus the
# seed-corpus generator make_corpus.  Run them with scripts/fuzz.mjs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUATKIT_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(quatkit_fuzz_targets text_parse text_format from_matrix euler exp_log batch mean_align magnitudes motion)
# -ffp-contract=off as in the tests: the batch target compares kernels with
# the scalar functions bit for bit.
set(quatkit_fuzz_flags -Wall -Wextra -Wpedantic -Wshadow -Werror -ffp-contract=off -g -O1
  -fno-omit-frame-pointer -fno-sanitize-recover=all)
foreach(target IN LISTS quatkit_fuzz_targets)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE quatkit::quatkit)
  target_compile_options(fuzz_${target} PRIVATE ${quatkit_fuzz_flags} -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

add_executable(make_corpus make_corpus.cpp)
target_link_libraries(make_corpus PRIVATE quatkit::quatkit)
target_compile_options(make_corpus PRIVATE ${quatkit_fuzz_flags})
