# libFuzzer targets, one per family of readers (clang only: configure with -DTSUN_FUZZ=ON, as
# the sanitize preset does). tools/run-fuzzers.sh runs each, seeded from samples/ and the
# bad-input corpus; what they find becomes corpus entries (tests/bad-input/make_corpus.py).
foreach(_f gltf mesh grid text cache)
  add_executable(tsun_fuzz_${_f} fuzz_${_f}.cpp)
  target_link_libraries(tsun_fuzz_${_f} PRIVATE tsun_styles tsun_core)
  tsun_link_image_code(tsun_fuzz_${_f})
  target_link_options(tsun_fuzz_${_f} PRIVATE -fsanitize=fuzzer)
endforeach()
