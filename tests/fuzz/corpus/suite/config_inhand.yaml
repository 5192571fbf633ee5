# The in-hand protocol of the original planner's experiment, on the project's own hands and objects: for every run
# the start and the goal orientation are drawn uniformly on SO(3) from the run's seed (the positions stay the task
# file's), and the goal is reached within 5 degrees. The protocol's hands of 3, 4 and 5 fingertips (the original's
# workspace boxes, no palm) hold primitive objects here; configs/suites/inhand-protocol.yaml gives them the
# original's objects.
seeds: 20
tasks:
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: task.yaml random: {orientations: so3}, goal_threshold_deg: 5}
