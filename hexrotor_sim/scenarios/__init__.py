"""Scenarios: the schema (pydantic), text expressions of ``t``, and the shipped scenario files (``*.yaml``, ``robustness/*.yaml``) beside them."""
