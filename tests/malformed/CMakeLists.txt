# The malformed-input corpus (README.md here): every case's command run on a copy of cases/, its exit status and
# message checked (cases marked pending are reported as skipped); and the committed corpus checked to be what
# make_corpus.py writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME malformed.corpus_is_generated
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py --check)
if(DEXPLAN_BUILD_PLUGINS)
  add_test(NAME malformed.corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.py
                   --dexplan $<TARGET_FILE:dexplan> --plugin-check $<TARGET_FILE:dexplan_plugin_check>
                   --plugins ${DEXPLAN_PLUGIN_OUTPUT_DIRECTORY} --bad-plugins ${DEXPLAN_BAD_PLUGIN_DIR} --jobs 2)
  # ASAN_OPTIONS: a crashing plugin given to the checker must end its child by the signal in the sanitizer build too.
  # LSAN_OPTIONS: urdfdom and assimp leak on some of the inputs they refuse (tests/fuzz/lsan_libraries.supp).
  set(lsan_options "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fuzz/lsan_libraries.supp")
  set_tests_properties(malformed.corpus PROPERTIES TIMEOUT 1500 LABELS e2e
                       ENVIRONMENT "ASAN_OPTIONS=handle_segv=0:handle_sigbus=0;${lsan_options}")
endif()
set_tests_properties(malformed.corpus_is_generated PROPERTIES LABELS unit)
