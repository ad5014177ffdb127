"""The robot's nodes built from the (effective) config alone, by name (what ``sarbot node NAME``,
``sarbot replay`` and the mission use); ``world`` and ``motors`` need the simulator and are built
by :func:`sarbot.mission.runner.robot_nodes`."""

from __future__ import annotations

from sarbot.config import Config
from sarbot.nodes.base import Node
from sarbot.nodes.control import ControlNode
from sarbot.nodes.localization import LocalizationNode
from sarbot.nodes.navigation import NavigationNode

NODE_NAMES = ("traversability", "victims", "localization", "navigation", "control")


def build_node(name: str, cfg: Config, state=None) -> Node:
    """One of the robot's nodes built as the mission builds it, from the (effective) config alone:
    ``traversability``, ``victims``, ``localization``, ``navigation`` (its waypoints come on
    ``operator/waypoints``), ``control`` (what ``sarbot replay`` runs); ``world`` and ``motors``
    need the simulator. ``state``: what the victims node (a :class:`~sarbot.victims.state.VictimsState`)
    or the navigation node (a :class:`~sarbot.navigation.progress.NavigationState`) goes on from and
    keeps; no other node takes one."""
    if state is not None and name not in ("victims", "navigation"):
        raise ValueError(f"only the victims and navigation nodes keep a state, not {name}")
    m = cfg.mission
    if name == "traversability":
        from sarbot.nodes.traversability import TraversabilityNode

        return TraversabilityNode(cfg, cfg.sim.camera_x_m)
    if name == "victims":
        from sarbot.nodes.victims import VictimsNode

        return VictimsNode(cfg, cfg.sim.camera_x_m, state=state)
    if name == "localization":
        return LocalizationNode(cfg.navigation, m.localization_rate_hz, m)
    if name == "navigation":
        return NavigationNode(None, cfg.navigation, m, camera_x_m=cfg.sim.camera_x_m, state=state)
    if name == "control":
        return ControlNode(cfg.control, None, m, cfg.sim.camera_x_m)
    raise ValueError(f"no node {name!r} to build from the config alone; expected one of {', '.join(NODE_NAMES)}")
