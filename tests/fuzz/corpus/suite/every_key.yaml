name: every key
seeds: 3
first_seed: 5
time_budget_s: 1.5
include: [other.yaml]
tasks:
  - task: task.yaml
    name: a
    seeds: 2
    first_seed: 10
    time_budget_s: 0.5
    start: [0, 0, 0.5, 0, 0, 0, 1]
    goal: [1, 0, 0.5, 0, 0, 0, 1]
    goal_threshold: 0.2
    timeout_s: 30
    set: {search: {seed: 3}, object: {surface_points: 10}}
  - task: task.yaml
    name: b
    goal_threshold_deg: 10
    random: {orientations: so3}
  - task: original
    seeds: 1
