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
  - Getting started: index.md
  - Environment: environment.md
  - Controllers: controllers.md
  - Benchmark: benchmark.md
  - Training: training.md
  - Performance: performance.md
  - Research log: research-log.md
exclude_docs: |
  hooks.py
  figures.py
  README.template.md
