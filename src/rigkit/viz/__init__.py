"""Headless PNG figures (matplotlib, Agg backend)."""
