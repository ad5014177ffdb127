"""Behaviour-based control (SPEC §3): behaviours, fusion strategies, safety layer, 2-D demo."""
