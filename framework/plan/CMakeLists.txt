target_sources(dexplan_framework PRIVATE plan.cc plan_io.cc session.cc verify.cc)
