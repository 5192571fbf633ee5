# Level 3 on the project's own tasks: every task of all.yaml and robots.yaml (their own seeds, 20 each) with the
# ceres_trajectory optimiser. `dexplan bench` reports, beside the success table, what the optimiser did to each
# found plan: its time, whether its result verified, and the execution time, accelerations and friction-cone
# margins before and after (docs/optimizer.md). Run with: dexplan bench configs/suites/level3.yaml --seeds 5
include: [all.yaml, robots.yaml]
set:
  optimizer: {plugin: ceres_trajectory}
