# The in-hand experiment of the original planner's authors (see ../shared/reference/hidex-results.md): their 11
# objects (meshes and surface points from ../shared/hidex-tasks/inhand/assets, which must lie beside the repository
# as in the development setup) in the hands of 3, 4 and 5 fingertips with the original's workspace boxes and no
# palm; start and goal orientations uniform on SO(3) per run, a 5 degree goal threshold, a 5 s budget, 150 runs per
# object. The objects are at scale 1 (the banana at 0.75, as in the original's inhand task): the authors' scales are
# not published. Run with: dexplan bench configs/suites/inhand-protocol.yaml
seeds: 150
tasks:
  - name: 3f_lego_duplo_b
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 3f_cylinder_l2_r1
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 3f_tuna_fish_can
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 4f_apple
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 4f_mug
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 4f_clamp
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 4f_power_drill
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 5f_airplane_toy_b
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 5f_banana
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl, scale: 0.75}
        surface_points_file: points.csv
  - name: 5f_lego_duplo_c
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
  - name: 5f_hammer
    task: task.yaml
    random: {orientations: so3}
    goal_threshold_deg: 5
    set:
      object:
        ellipsoid: null
        cylinder: null
        mesh: {file: cube.stl}
        surface_points_file: points.csv
