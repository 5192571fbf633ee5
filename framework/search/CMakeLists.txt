target_sources(dexplan_framework PRIVATE checks.cc level1.cc level2.cc planner.cc rrt.cc)
