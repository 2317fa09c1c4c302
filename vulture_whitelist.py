"""Names that vulture (``make lint``) cannot see used, each with the reason.

This file is never imported; vulture reads the names below as uses.
"""
# ruff: noqa

# tests/io/test_settings.py: a dataclass field that the settings loader sets by name
verbose
# tests/web/conftest.py: uvicorn's Server polls should_exit to stop
should_exit
