"""Victim detection as part of perception: the fused detector lives in :mod:`sarbot.victims`.

Re-exported here so ``sarbot.perception.victims.VictimDetector`` works as the
perception pipeline names it.
"""

from sarbot.victims.detect import (
                                   KIND_COLOURS,
                                   Detection,
                                   GroundPrior,
                                   VictimDetector,
                                   draw_detections,
                                   merge_same_kind,
                                   stock_upper_body_path,
)
from sarbot.victims.track import (
                                   VictimReport,
                                   VictimTracker,
                                   box_disparity,
                                   detection_in_robot_frame,
                                   nearest_surface_disparity,
                                   robot_to_map,
)

__all__ = [
                                   "KIND_COLOURS",
                                   "Detection",
                                   "GroundPrior",
                                   "VictimDetector",
                                   "VictimReport",
                                   "VictimTracker",
                                   "box_disparity",
                                   "detection_in_robot_frame",
                                   "draw_detections",
                                   "merge_same_kind",
                                   "nearest_surface_disparity",
                                   "robot_to_map",
                                   "stock_upper_body_path",
]
