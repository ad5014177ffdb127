"""The simulated crisis site (MuJoCo): generated worlds, the skid-steer robot, stereo rendering,
GPS, ground truth and dataset export.

Rendering is headless: ``MUJOCO_GL`` defaults to ``egl`` here (``osmesa`` also works) and must
be set before MuJoCo is imported, which is why this package sets it on import.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
if os.environ["MUJOCO_GL"] == "osmesa":
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

from sarbot.sim.scenarios import SCENARIOS, check_scenario_name, generate  # noqa: E402

__all__ = ["SCENARIOS", "check_scenario_name", "generate"]
