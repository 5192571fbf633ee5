# The Level-3 optimisers dexplan ships, each built with dexplan_add_plugin() against the SDK only.
add_subdirectory(ceres_trajectory)
