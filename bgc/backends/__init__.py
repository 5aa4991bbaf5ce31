"""Compiled backends: generated C built into shared libraries and integrated by SUNDIALS."""
