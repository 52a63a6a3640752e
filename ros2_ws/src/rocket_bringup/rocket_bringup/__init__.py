"""Launcher, recorder, in-process runner, config and CLI of the rocket twin."""
