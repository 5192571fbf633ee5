# The task files of the hands shipped for the urdf_hand robot (configs/robots/), 20 seeds each (seeds 1 to 20)
# with their own budgets; the cube also with random start and goal orientations (the in-hand protocol's way).
# Run with: dexplan bench configs/suites/urdf-hands.yaml
seeds: 20
tasks:
  - task: ../four_finger_hand_cube.yaml
  - name: four_finger_hand_cube_so3
    task: ../four_finger_hand_cube.yaml
    random: {orientations: so3}
  - task: ../three_finger_hand_pivot.yaml
  - task: ../three_finger_hand_slide_pick.yaml
