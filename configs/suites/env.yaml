# The environment-contact tasks: the project's own task files in configs/, 20 seeds each (seeds 1 to 20), each
# with its own time budget. Run with: dexplan bench configs/suites/env.yaml
seeds: 20
tasks:
  - task: ../pick_card.yaml
  - task: ../bookshelf.yaml
  - task: ../peg_out_hole.yaml
  - task: ../flip_against_wall_quasistatic.yaml
  - task: ../flip_against_wall_quasidynamic.yaml
  - task: ../pushing.yaml
  - task: ../push_along_wall.yaml
