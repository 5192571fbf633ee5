# The original authors' in-hand experiment (inhand-protocol.yaml) with the shipped four-finger URDF hand
# (configs/four_finger_hand_cube.yaml, in centimetres) instead of free fingertips: their 11 objects, each scaled
# so that its bounding box's diagonal is about 8 cm (a hand-sized object; the authors' scales are not published,
# and at scale 1 the objects are 1 to 9 cm), start and goal orientations uniform on SO(3) per run, a 5 degree goal
# threshold, 5 s budgets, 20 seeds each. Needs ../shared beside the repository.
# Run with: dexplan bench configs/suites/inhand-protocol-four-finger-hand.yaml
seeds: 20
tasks:
  - name: 4fh_lego_duplo_b
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/b_lego_duplo.stl, scale: 4.5}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/b_lego_duplo.csv
  - name: 4fh_cylinder_l2_r1
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/cylindar_l_2_r_1.stl, scale: 1.9}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/cylindar_l_2_r_1.csv
        negate_normals: true    # the normals in this file point out of the cylinder
  - name: 4fh_tuna_fish_can
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/tuna_fish_can.stl, scale: 5.9}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/tuna_fish_can.csv
  - name: 4fh_apple
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/apple.stl, scale: 4.8}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/apple.csv
  - name: 4fh_mug
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/mug.stl, scale: 3.7}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/mug.csv
  - name: 4fh_clamp
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/clamp.stl, scale: 3.0}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/clamp.csv
  - name: 4fh_power_drill
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/power_drill.stl, scale: 1.4}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/power_drill.csv
  - name: 4fh_airplane_toy_b
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/airplanetoy_b.stl, scale: 3.8}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/airplanetoy_b.csv
  - name: 4fh_banana
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/banana.stl, scale: 1.5}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/banana.csv
  - name: 4fh_lego_duplo_c
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/c_lego_duplo.stl, scale: 3.0}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/c_lego_duplo.csv
  - name: 4fh_hammer
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        box: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/hammer.stl, scale: 0.9}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/hammer.csv
