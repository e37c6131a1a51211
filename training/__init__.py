"""Evaluation (and, later, training) commands for underactuated-env.

``python -m training.evaluate`` runs any policy (the reference controller, trivial
baselines, or a stable-baselines3 model) on seeded episodes and writes JSON and CSV.
"""
