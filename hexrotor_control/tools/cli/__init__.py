"""Thin front ends, one per console script: parse the arguments, resolve the run, call a library function, print. Nothing imports them."""
