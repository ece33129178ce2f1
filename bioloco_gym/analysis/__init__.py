"""Gait metrics and plots from contact and oscillator time series (no simulator needed)."""
