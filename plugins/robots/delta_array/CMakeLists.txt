dexplan_add_plugin(robot_delta_array KIND robot SOURCES delta_array.cc linear_delta.cc routes.cc PLUGINS delta_array)
dexplan_warnings(robot_delta_array)
dexplan_robot_plugin_tests(robot_delta_array test/delta_array_test.cc)
