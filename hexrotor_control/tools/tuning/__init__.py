"""Gain tuning with Optuna: the search space, the objective on the training campaign, the study."""
