"""Shared fixtures: every test sees the package from the checkout."""
