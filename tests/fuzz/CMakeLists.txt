# Fuzz targets of the readers of untrusted input (README.md here). Each <target>_fuzzer.cc defines
# LLVMFuzzerTestOneInput and builds two ways:
#  - DEXPLAN_BUILD_FUZZERS=ON (the `fuzz` preset: clang++-14, everything compiled with
#    -fsanitize=fuzzer-no-link,address,undefined): fuzz_<target>, a libFuzzer fuzzer;
#  - otherwise (the normal build with its tests, any compiler): fuzz_replay_<target>, which replays the committed
#    corpus/<target>/ and regressions/<target>/ under ctest (seconds), and reports pending/<target>/ (inputs of
#    findings not fixed yet) as skipped while any still fails.
set(dexplan_fuzz_targets task_file original_folder surface_csv mesh plan_json suite manifest urdf)
set(dexplan_fuzz_libs_task_file dexplan_config dexplan_world)
set(dexplan_fuzz_libs_original_folder dexplan_config dexplan_world)
set(dexplan_fuzz_libs_surface_csv dexplan_world)
set(dexplan_fuzz_libs_mesh dexplan_world)
set(dexplan_fuzz_libs_plan_json dexplan_plan)
set(dexplan_fuzz_libs_suite dexplan_bench)
set(dexplan_fuzz_libs_manifest dexplan_bench)
set(dexplan_fuzz_libs_urdf urdf_hand_core)
# The URDF reader is the urdf_hand plugin's static library; a build without the plugins (the fuzz preset) builds
# that library alone.
if(NOT TARGET urdf_hand_core)
  set(DEXPLAN_URDF_HAND_CORE_ONLY ON)
  add_subdirectory(${PROJECT_SOURCE_DIR}/plugins/robots/urdf_hand ${CMAKE_CURRENT_BINARY_DIR}/urdf_hand_core)
endif()

if(DEXPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEXPLAN_BUILD_FUZZERS needs clang with libFuzzer: configure with the fuzz preset "
                        "(cmake --preset fuzz; ./setup.sh --fuzz installs clang-14 and its runtime)")
  endif()
  # The sanitizers' runtime is a shared library (-shared-libasan, so that the instrumented modules, linked with
  # --no-undefined, resolve it); the fuzzers find it by their run path. libFuzzer is linked as the archive it is,
  # what -fsanitize=fuzzer would link, because that flag puts libstdc++ before the sanitizer runtime in the
  # fuzzer's libraries, and ASan must come first.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE dexplan_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.fuzzer-x86_64.a
                  OUTPUT_VARIABLE dexplan_libfuzzer OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${dexplan_asan_runtime}" OR NOT EXISTS "${dexplan_libfuzzer}")
    message(FATAL_ERROR "no libFuzzer or ASan runtime for ${CMAKE_CXX_COMPILER}: ./setup.sh --fuzz installs them "
                        "(apt-get install clang-14 libclang-rt-14-dev)")
  endif()
  get_filename_component(dexplan_asan_runtime_dir "${dexplan_asan_runtime}" DIRECTORY)
  add_custom_target(dexplan_fuzzers)
endif()

foreach(t IN LISTS dexplan_fuzz_targets)
  if(DEXPLAN_BUILD_FUZZERS)
    set(exe fuzz_${t})
    add_executable(${exe} ${t}_fuzzer.cc fuzz_support.cc)
    target_link_libraries(${exe} PRIVATE ${dexplan_libfuzzer})
    target_link_options(${exe} PRIVATE LINKER:-rpath,${dexplan_asan_runtime_dir})
    add_dependencies(dexplan_fuzzers ${exe})
  else()
    set(exe fuzz_replay_${t})
    add_executable(${exe} ${t}_fuzzer.cc fuzz_support.cc replay_main.cc)
  endif()
  target_link_libraries(${exe} PRIVATE ${dexplan_fuzz_libs_${t}})
  dexplan_warnings(${exe})
  if(DEXPLAN_BUILD_TESTS)
    set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    if(DEXPLAN_BUILD_FUZZERS)
      add_test(NAME fuzz.${t}.replay COMMAND ${exe} -runs=0 ${corpus} ${regressions})
    else()
      add_test(NAME fuzz.${t}.replay COMMAND ${exe} ${corpus} ${regressions})
      if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/pending/${t})
        add_test(NAME fuzz.${t}.pending COMMAND ${exe} --pending ${CMAKE_CURRENT_SOURCE_DIR}/pending/${t})
        set_tests_properties(fuzz.${t}.pending PROPERTIES SKIP_RETURN_CODE 77 LABELS unit TIMEOUT 300
                             ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
      endif()
    endif()
    # A sanitizer build's replays leave out the leaks of lsan.supp (a library's own, that no input of ours reaches
    # but through the library's bug).
    set_tests_properties(fuzz.${t}.replay PROPERTIES LABELS unit TIMEOUT 300
                         ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  endif()
endforeach()
