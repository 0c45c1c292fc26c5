"""Names shared by every module."""

LEGS = ("A", "B", "C")
"""The active legs (actuators), in the order of every axis of length 3 that is "leg"."""
