site_name: underactuated-env
site_description: The planar 2R arm with a passive elbow as a Gymnasium benchmark, with the three-phase steering controller as its reference policy
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
hooks:
  - docs/hooks.py
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
nav:
  - Overview: index.md
  - Environment: environment.md
  - Reference controller: reference-controller.md
  - Minimum-time steering: optimal-control.md
  - Performance: performance.md
  - RL baselines: rl-baselines.md
  - Reverse curriculum: reverse-curriculum.md
  - Time-varying feedback: time-varying-feedback.md
  - Learned planners: learned-planners.md
  - Cycle clone: cycle-clone.md
  - Robustness: robustness.md
  - Evaluation harness: evaluation.md
exclude_docs: |
  hooks.py
