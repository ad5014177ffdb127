"""What every victim detector reports (the cascades, the verifier, the network)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Detection:
    """One detection: ``kind`` (head-left, head-right, other-pose, upper-body, standing), box
    (x, y, w, h) in image pixels (origin top-left), ``score``: windows merged, a verifier's
    boosted score (higher: more body-like) or the network's peak heat (0–1)."""

    kind: str
    x: int
    y: int
    w: int
    h: int
    score: float

    @property
    def box(self) -> tuple[int, int, int, int]:
        return (self.x, self.y, self.w, self.h)
