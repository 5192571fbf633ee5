box_object:
  shape: [1, 1, 1]
  contact_file: "assets/points.csv"
  negate_contact_normal: false
  disabled_normal_directions: [[0, 0, -1], [0, 0, 1]]
maximum_surface_contact_points: 50
environment:
  block_1:
    dimension: [8, 8, 1]
    location: [0, 0, -0.5]
characteristic_length: 1
robot_object_friction_coefficient: 0.8
environment_object_friction_coefficient: 0.8
task_dynamics: "quasidynamic"
object_weight: [0, 0, -1, 0, 0, 0]
free_sphere_robot:
  number_of_contacts: 1
  radius: 0.1
  patch_contact: true
object_start_pose: [0, 0, 0.5, 0, 0, 0, 1]
object_goal_pose: [1, 0, 0.5, 0, 0, 0, 1]
random_seed: 1
rrt_options:
  max_samples: 50
  goal_biased_prob: 0.9
  goal_thr: [0.1]
  extend_epsilon:
    translation: 0.7
    rotation_degree: 120
  weight:
    rotation: 1
    translation: 1
  sample:
    position_upper_bound: [2, 2, 0.5]
    position_lower_bound: [-2, -2, 0.5]
    rotation:
      SO3_enabled: false
      axis: [0, 0, 1]
mcts_options:
  max_time: 2
  l1_1st_max_iterations: 10
  l1_max_iterations: 1
  l2_1st_max_iterations: 10
  l2_max_iterations: 1
  final_l2_1st_max_iterations: 20
  final_l2_max_iterations: 5
grasp_measure_charac_length: -1.0
level_1_reward: "CMGLevel1Reward"
level_2_reward: "CMGLevel2Reward"
action_probability_L2: "env"
