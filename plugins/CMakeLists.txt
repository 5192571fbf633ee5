# The plugins shipped with dexplan, each built with dexplan_add_plugin() against the SDK only.
add_subdirectory(mechanics)
add_subdirectory(robots)
add_subdirectory(tasks)
add_subdirectory(optimizers)
