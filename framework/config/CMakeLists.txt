# framework/config: YAML to Config with positions, strict map reading, task files (translated into the world's
# description and the search's options) and the original planner's task folders.
dexplan_module(config SOURCES yaml_config.cc config_reader.cc task_file.cc task_source.cc hidex_import.cc
  DEPENDS dexplan_world dexplan_search
  PRIVATE_DEPENDS yaml-cpp)
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(config dexplan_config_tests
    SOURCES test/yaml_config_test.cc test/task_file_test.cc test/hidex_import_test.cc)
endif()
