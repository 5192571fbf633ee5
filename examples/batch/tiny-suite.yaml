# A small suite for trying examples/batch (and its test): two task files, two seeds each, budgets far above what
# they need so that their plans depend on the seed only.
seeds: 2
time_budget_s: 60
tasks:
  - task: ../../configs/pushing.yaml
  - task: ../../configs/pick_card.yaml
