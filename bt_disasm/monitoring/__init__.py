"""Watching a run while it happens: a Groot2-protocol server for the live tree, and real-time pacing."""
