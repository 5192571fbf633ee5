dexplan_add_plugin(mechanics_none KIND mechanics SOURCES none.cc PLUGINS none)
dexplan_warnings(mechanics_none)
