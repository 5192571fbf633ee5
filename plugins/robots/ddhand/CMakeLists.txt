dexplan_add_plugin(robot_ddhand KIND robot SOURCES ddhand.cc kinematics.cc relocation.cc PLUGINS ddhand)
dexplan_warnings(robot_ddhand)
dexplan_robot_plugin_tests(robot_ddhand test/ddhand_test.cc TEST_PREFIX "ddhand.")
