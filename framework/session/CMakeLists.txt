# framework/session: one planning problem made ready and run: the task's plugins, its world, the search, Level 3,
# plan building and verification.
dexplan_module(session SOURCES session.cc task_plugins.cc
  DEPENDS dexplan_config dexplan_plugin_host dexplan_search dexplan_plan dexplan_world)
target_compile_definitions(dexplan_session PRIVATE DEXPLAN_FRAMEWORK_VERSION="${PROJECT_VERSION}")
