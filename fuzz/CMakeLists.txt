# Fuzz build: clang with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
# The core library is instrumented for coverage; the app, tests and benchmarks are not built.
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DWHEELSOIL_FUZZ=ON -DWHEELSOIL_BENCHMARKS=OFF
#   cmake --build build/fuzz && bash scripts/fuzz.sh 60
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WHEELSOIL_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(WHEELSOIL_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_compile_options(wheelsoil_core PRIVATE -fsanitize=fuzzer-no-link ${WHEELSOIL_FUZZ_FLAGS})

add_executable(wheelsoil_fuzz_scenario fuzz_scenario.cpp)
target_compile_options(wheelsoil_fuzz_scenario PRIVATE -fsanitize=fuzzer ${WHEELSOIL_FUZZ_FLAGS})
target_link_options(wheelsoil_fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(wheelsoil_fuzz_scenario PRIVATE wheelsoil_core wheelsoil_warnings)
