# Ablation (branch_order, quick profile): the order of the branches after the spine (the control algorithm's depth-first walk).
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/branch_order.yaml.
format: anthroplan-sweep/1
name: branch_order-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: right-left-head, args: [--branch-order, "right_arm,left_arm,head,right_leg,left_leg"]}
  - {label: left-right-head, args: [--branch-order, "left_arm,right_arm,head,right_leg,left_leg"]}
  - {label: head-right-left, args: [--branch-order, "head,right_arm,left_arm,right_leg,left_leg"]}
seeds: [1]
