"""Plain geometry records for the generated world, and their MJCF text."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z), MuJoCo's order, of a 3×3 rotation matrix."""
    R = np.asarray(R, dtype=np.float64)
    t = np.trace(R)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    q = np.asarray(q)
    return q / np.linalg.norm(q)


def rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]], dtype=np.float64)


def rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], dtype=np.float64)


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]], dtype=np.float64)


def rotvec(v) -> np.ndarray:
    """Rotation matrix of a rotation vector (axis · angle, rad)."""
    v = np.asarray(v, dtype=np.float64)
    a = float(np.linalg.norm(v))
    if a < 1e-12:
        return np.eye(3)
    k = v / a
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def _fmt(values) -> str:
    return " ".join(f"{float(v):.5g}" for v in np.ravel(values))


@dataclass
class GeomSpec:
    """One static geom in map coordinates.

    ``kind`` is what the ground truth calls it: ``ground``, ``obstacle``, ``low`` (debris
    lower than the drivable step, counted as ground), or ``person``; ``owner`` is the
    index of the object (person or obstacle) it belongs to.
    """

    name: str
    type: str  # box | sphere | capsule | cylinder | ellipsoid
    size: tuple
    pos: tuple = (0.0, 0.0, 0.0)
    R: np.ndarray | None = None
    fromto: tuple | None = None
    rgba: tuple = (0.5, 0.5, 0.5, 1.0)
    material: str | None = None
    kind: str = "obstacle"
    owner: int = -1
    extra: dict = field(default_factory=dict)

    def lowest_z(self) -> float:
        """Lowest point (m) of the geom (exact for spheres, capsules, ellipsoids, boxes)."""
        R = np.eye(3) if self.R is None else self.R
        if self.fromto is not None:
            a, b = np.asarray(self.fromto[:3]), np.asarray(self.fromto[3:])
            return float(min(a[2], b[2]) - self.size[0])
        p = np.asarray(self.pos, dtype=np.float64)
        if self.type == "sphere":
            return float(p[2] - self.size[0])
        if self.type in ("ellipsoid",):
            return float(p[2] - np.sqrt(np.sum((R[2, :] * np.asarray(self.size)) ** 2)))
        if self.type == "box":
            return float(p[2] - np.sum(np.abs(R[2, :]) * np.asarray(self.size)))
        if self.type in ("cylinder", "capsule"):
            r, h = self.size[0], self.size[1]
            axis = R[:, 2]
            extra = r if self.type == "capsule" else r * np.sqrt(max(0.0, 1 - axis[2] ** 2))
            return float(p[2] - abs(axis[2]) * h - extra)
        raise ValueError(f"unknown geom type {self.type!r}")

    def highest_z(self) -> float:
        """Highest point (m), by symmetry of the shapes around their centre."""
        if self.fromto is not None:
            a, b = np.asarray(self.fromto[:3]), np.asarray(self.fromto[3:])
            return float(max(a[2], b[2]) + self.size[0])
        return float(2 * self.pos[2] - self.lowest_z())

    def shifted(self, dz: float) -> "GeomSpec":
        """The same geom moved up by ``dz`` metres."""
        ft = None if self.fromto is None else tuple(np.asarray(self.fromto) + np.array([0, 0, dz, 0, 0, dz]))
        return GeomSpec(self.name, self.type, self.size, (self.pos[0], self.pos[1], self.pos[2] + dz), self.R, ft,
                        self.rgba, self.material, self.kind, self.owner, dict(self.extra))

    def xml(self) -> str:
        attrs = [f'name="{self.name}"', f'type="{self.type}"']
        if self.fromto is not None:
            attrs.append(f'size="{_fmt(self.size[:1])}"')
            attrs.append(f'fromto="{_fmt(self.fromto)}"')
        else:
            attrs.append(f'size="{_fmt(self.size)}"')
            attrs.append(f'pos="{_fmt(self.pos)}"')
            if self.R is not None:
                attrs.append(f'quat="{_fmt(quat_from_matrix(self.R))}"')
        if self.material:
            attrs.append(f'material="{self.material}"')
            if tuple(self.rgba) != (0.5, 0.5, 0.5, 1.0):
                attrs.append(f'rgba="{_fmt(self.rgba)}"')
        else:
            attrs.append(f'rgba="{_fmt(self.rgba)}"')
        for k, v in self.extra.items():
            attrs.append(f'{k}="{v}"')
        return "<geom " + " ".join(attrs) + "/>"
