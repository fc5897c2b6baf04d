"""Robustness margins: how far each uncertainty can grow before a pair stops meeting the bound (``hexrotor-margins``)."""
