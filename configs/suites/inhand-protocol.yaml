# The in-hand experiment of the original planner's authors (see ../shared/reference/hidex-results.md): their 11
# objects (meshes and surface points from ../shared/hidex-tasks/inhand/assets, which must lie beside the repository
# as in the development setup) in the hands of 3, 4 and 5 fingertips with the original's workspace boxes and no
# palm; start and goal orientations uniform on SO(3) per run, a 5 degree goal threshold, a 5 s budget, 150 runs per
# object. The objects are at scale 1 (the banana at 0.75, as in the original's inhand task): the authors' scales are
# not published. Run with: dexplan bench configs/suites/inhand-protocol.yaml
seeds: 150
tasks:
  - name: 3f_lego_duplo_b
    task: ../inhand_protocol_3_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/b_lego_duplo.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/b_lego_duplo.csv
  - name: 3f_cylinder_l2_r1
    task: ../inhand_protocol_3_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/cylindar_l_2_r_1.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/cylindar_l_2_r_1.csv
        negate_normals: true    # the normals in this file point out of the cylinder
  - name: 3f_tuna_fish_can
    task: ../inhand_protocol_3_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/tuna_fish_can.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/tuna_fish_can.csv
  - name: 4f_apple
    task: ../inhand_protocol_4_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/apple.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/apple.csv
  - name: 4f_mug
    task: ../inhand_protocol_4_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/mug.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/mug.csv
  - name: 4f_clamp
    task: ../inhand_protocol_4_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/clamp.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/clamp.csv
  - name: 4f_power_drill
    task: ../inhand_protocol_4_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/power_drill.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/power_drill.csv
  - name: 5f_airplane_toy_b
    task: ../inhand_protocol_5_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/airplanetoy_b.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/airplanetoy_b.csv
  - name: 5f_banana
    task: ../inhand_protocol_5_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/banana.stl, scale: 0.75}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/banana.csv
  - name: 5f_lego_duplo_c
    task: ../inhand_protocol_5_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/c_lego_duplo.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/c_lego_duplo.csv
  - name: 5f_hammer
    task: ../inhand_protocol_5_fingers.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: ../../../shared/hidex-tasks/inhand/assets/hammer.stl}
        surface_points_file: ../../../shared/hidex-tasks/inhand/assets/hammer.csv
