"""People for the simulated site: articulated bodies with head, hair, skin, clothes and limbs.

A person is a small skeleton (pelvis, waist, chest, neck, head, shoulders, elbows,
wrists, hips, knees, ankles) posed by joint rotations and placed in the map. Each bone
is dressed with capsules and ellipsoids: skin on the head, neck and hands (and forearms
with short sleeves), hair or a helmet, a shirt or jacket, trousers and shoes in varied
colours, in several body sizes. The bodies are static once placed on the ground: the
poses are chosen to rest on it (torso and pelvis touching, limbs at most a few cm
above).

Person frame (before placing): standing, feet at z = 0, facing +x, left = +y, up = +z.
Rotations (rad) follow the right-hand rule about the body's axes at rest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sarbot.sim.geoms import GeomSpec, rot_x, rot_y, rot_z, rotvec

POSES = ("prone", "supine", "curled", "sitting", "standing")
"""Poses: face down (the chapter's victims), on the back, curled on the side, sitting, standing."""

SKIN = [(0.96, 0.80, 0.69), (0.90, 0.70, 0.55), (0.78, 0.57, 0.42), (0.62, 0.42, 0.29), (0.45, 0.30, 0.20), (0.33, 0.22, 0.15)]
HAIR = [(0.08, 0.06, 0.05), (0.25, 0.15, 0.08), (0.45, 0.30, 0.15), (0.75, 0.60, 0.35), (0.55, 0.55, 0.55), (0.60, 0.25, 0.10)]
SHIRT = [(0.80, 0.15, 0.12), (0.15, 0.30, 0.70), (0.20, 0.55, 0.25), (0.90, 0.90, 0.88), (0.15, 0.15, 0.17),
         (0.85, 0.70, 0.15), (0.55, 0.25, 0.55), (0.35, 0.55, 0.75), (0.60, 0.45, 0.30), (0.95, 0.50, 0.60)]
TROUSERS = [(0.12, 0.18, 0.35), (0.20, 0.20, 0.22), (0.35, 0.30, 0.22), (0.45, 0.40, 0.30), (0.10, 0.10, 0.10), (0.30, 0.35, 0.25)]
SHOES = [(0.10, 0.08, 0.07), (0.35, 0.22, 0.12), (0.85, 0.85, 0.85), (0.20, 0.20, 0.25)]
HIVIS = [(1.0, 0.45, 0.05), (0.85, 0.95, 0.10)]
HELMET = [(0.95, 0.85, 0.10), (0.95, 0.95, 0.95), (0.90, 0.35, 0.05)]

# skeleton: name -> (parent, rest position in the person frame for a 1.75 m person)
_SKELETON = {
    "pelvis": (None, (0.0, 0.0, 0.95)),
    "waist": ("pelvis", (0.0, 0.0, 0.97)),
    "chest": ("waist", (0.0, 0.0, 1.30)),
    "neck": ("chest", (0.0, 0.0, 1.46)),
    "head": ("neck", (0.0, 0.0, 1.63)),
    "l_shoulder": ("chest", (0.0, 0.19, 1.42)),
    "l_elbow": ("l_shoulder", (0.0, 0.205, 1.14)),
    "l_wrist": ("l_elbow", (0.0, 0.215, 0.89)),
    "l_hand": ("l_wrist", (0.0, 0.215, 0.80)),
    "r_shoulder": ("chest", (0.0, -0.19, 1.42)),
    "r_elbow": ("r_shoulder", (0.0, -0.205, 1.14)),
    "r_wrist": ("r_elbow", (0.0, -0.215, 0.89)),
    "r_hand": ("r_wrist", (0.0, -0.215, 0.80)),
    "l_hip": ("pelvis", (0.0, 0.09, 0.91)),
    "l_knee": ("l_hip", (0.0, 0.10, 0.50)),
    "l_ankle": ("l_knee", (0.0, 0.10, 0.09)),
    "l_toe": ("l_ankle", (0.17, 0.10, 0.03)),
    "r_hip": ("pelvis", (0.0, -0.09, 0.91)),
    "r_knee": ("r_hip", (0.0, -0.10, 0.50)),
    "r_ankle": ("r_knee", (0.0, -0.10, 0.09)),
    "r_toe": ("r_ankle", (0.17, -0.10, 0.03)),
}


@dataclass(frozen=True)
class Appearance:
    """How a person looks: colours (RGB 0–1), size and build."""

    skin: tuple
    hair: tuple
    shirt: tuple
    trousers: tuple
    shoes: tuple
    scale: float  # body height / 1.75 m
    girth: float  # radii multiplier
    long_sleeves: bool
    long_hair: bool
    helmet: tuple | None = None

    @classmethod
    def random(cls, rng: np.random.Generator, responder: bool = False) -> "Appearance":
        pick = lambda seq: tuple(seq[int(rng.integers(len(seq)))])  # noqa: E731
        return cls(
            skin=pick(SKIN),
            hair=pick(HAIR),
            shirt=pick(HIVIS) if responder else pick(SHIRT),
            trousers=pick(TROUSERS),
            shoes=pick(SHOES),
            scale=float(rng.uniform(0.82, 1.08) if responder or rng.random() > 0.12 else rng.uniform(0.6, 0.75)),
            girth=float(rng.uniform(0.88, 1.25)),
            long_sleeves=bool(responder or rng.random() < 0.5),
            long_hair=bool(rng.random() < 0.35),
            helmet=pick(HELMET) if responder else None,
        )


def pose_rotations(pose: str, rng: np.random.Generator) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Root rotation and joint rotations (person-frame rotation vectors) for a pose, with jitter."""
    j = lambda s=0.08: float(rng.normal(0.0, s))  # noqa: E731
    rot: dict[str, np.ndarray] = {}
    if pose == "standing":
        root = np.eye(3)
        rot["l_shoulder"] = np.array([0.12 + j(), 0, 0])
        rot["r_shoulder"] = np.array([-0.12 + j(), 0, 0])
        if rng.random() < 0.3:  # waving / pointing
            rot["r_shoulder"] = np.array([-2.2 + j(0.2), 0, 0])
        rot["l_elbow"] = np.array([0, -0.2 + j(), 0])
        rot["r_elbow"] = np.array([0, -0.2 + j(), 0])
        rot["l_hip"] = np.array([0.04, 0, 0])
        rot["r_hip"] = np.array([-0.04, 0, 0])
        rot["neck"] = np.array([0, j(0.1), j(0.3)])
    elif pose in ("prone", "supine"):
        s = 1.0 if pose == "prone" else -1.0
        root = rot_y(s * np.pi / 2)
        arms_up = rng.random() < 0.4
        for side, sgn in (("l", 1.0), ("r", -1.0)):
            if arms_up and (side == "l" or rng.random() < 0.5):
                # arm above the head, lying on the ground beside it
                rot[f"{side}_shoulder"] = np.array([sgn * 0.3 + j(), -(2.75 if s > 0 else 3.05) + j(0.1), 0])
                rot[f"{side}_elbow"] = np.array([0, -0.3 * s + j(), 0])
            else:
                rot[f"{side}_shoulder"] = np.array([sgn * (0.15 + abs(j(0.15))), -s * 0.14, 0])
                rot[f"{side}_elbow"] = np.array([0, -s * 0.05 + j(0.05), 0])
        for side, sgn in (("l", 1.0), ("r", -1.0)):
            rot[f"{side}_hip"] = np.array([sgn * (0.08 + abs(j(0.08))), -s * 0.10, 0])
            rot[f"{side}_knee"] = np.array([0, s * 0.05 + abs(j(0.1)) * (1 if s > 0 else 0), 0])
            rot[f"{side}_ankle"] = np.array([0, 1.15 if s > 0 else 0.25, 0])
        if s > 0 and rng.random() < 0.5:  # one leg drawn up sideways (recovery-position like)
            side = "l" if rng.random() < 0.5 else "r"
            sgn = 1.0 if side == "l" else -1.0
            rot[f"{side}_hip"] = np.array([sgn * 0.9, -0.25, 0])
            rot[f"{side}_knee"] = np.array([0, 0.2, 0])
        rot["neck"] = np.array([0, 0, (1 if rng.random() < 0.5 else -1) * 0.9]) if s > 0 else np.array([0, j(0.1), j(0.3)])
    elif pose == "curled":
        root = rot_y(np.pi / 2) @ rot_z(np.pi / 2)  # lying on the right side, facing +y
        rot["waist"] = np.array([0, 0.3 + j(), 0])
        rot["neck"] = np.array([0, 0.4 + j(), 0])
        for side in ("l", "r"):
            rot[f"{side}_hip"] = np.array([0, -1.5 + j(0.15), 0])
            rot[f"{side}_knee"] = np.array([0, 1.7 + j(0.15), 0])
            rot[f"{side}_shoulder"] = np.array([0, -1.2 + j(0.2), 0])
            rot[f"{side}_elbow"] = np.array([0, -1.3 + j(0.2), 0])
            rot[f"{side}_ankle"] = np.array([0, 0.6, 0])
        rot["l_hip"] = rot["l_hip"] + np.array([0.0, -0.2, 0])
    elif pose == "sitting":
        root = np.eye(3)
        rot["waist"] = np.array([0, -0.15 + j(), 0])
        for side, sgn in (("l", 1.0), ("r", -1.0)):
            rot[f"{side}_hip"] = np.array([sgn * 0.15, -1.5 + j(0.05), 0])
            rot[f"{side}_knee"] = np.array([0, 0.1 + abs(j(0.15)), 0])
            rot[f"{side}_shoulder"] = np.array([sgn * 0.2, 0.35 + j(0.1), 0])
            rot[f"{side}_elbow"] = np.array([0, -0.3, 0])
        rot["neck"] = np.array([0, 0.3 + j(), j(0.3)])
    else:
        raise ValueError(f"unknown pose {pose!r}; valid poses: {', '.join(POSES)}")
    return root, {k: rotvec(v) for k, v in rot.items()}


def forward_kinematics(root_R: np.ndarray, rotations: dict[str, np.ndarray], scale: float) -> tuple[dict, dict]:
    """Joint positions and world rotations (person frame, feet at 0 before placing)."""
    pos: dict[str, np.ndarray] = {}
    Rw: dict[str, np.ndarray] = {}
    for name, (parent, rest) in _SKELETON.items():
        local = rotations.get(name, np.eye(3))
        rest = np.asarray(rest) * scale
        if parent is None:
            pos[name] = root_R @ rest
            Rw[name] = root_R @ local
        else:
            prest = np.asarray(_SKELETON[parent][1]) * scale
            pos[name] = pos[parent] + Rw[parent] @ (rest - prest)
            Rw[name] = Rw[parent] @ local
    return pos, Rw


def _rgba(c) -> tuple:
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


def person_geoms(prefix: str, pose: str, app: Appearance, rng: np.random.Generator) -> tuple[list[GeomSpec], dict]:
    """Geoms of one person in the person frame with the lowest point at z = 0.

    Returns the geoms and keypoints (``head``, ``pelvis``, ``feet``: 3-vectors).
    """
    root, rots = pose_rotations(pose, rng)
    s, g = app.scale, app.girth
    P, Rw = forward_kinematics(root, rots, s)
    skin, cloth, legs = _rgba(app.skin), _rgba(app.shirt), _rgba(app.trousers)
    geoms: list[GeomSpec] = []

    def cap(part, a, b, r, rgba):
        geoms.append(GeomSpec(f"{prefix}/{part}", "capsule", (r,), fromto=tuple(np.r_[P[a], P[b]]), rgba=rgba, kind="person"))

    def ell(part, center, R, axes, rgba):
        geoms.append(GeomSpec(f"{prefix}/{part}", "ellipsoid", tuple(axes), pos=tuple(center), R=R, rgba=rgba, kind="person"))

    # torso (shirt), pelvis (trousers)
    torso_c = P["waist"] + Rw["waist"] @ (np.array([0, 0, 0.2]) * s)
    ell("torso", torso_c, Rw["waist"], np.array([0.115 * g, 0.175 * g, 0.27]) * s, cloth)
    ell("pelvis", P["pelvis"] + Rw["pelvis"] @ (np.array([0, 0, -0.02]) * s), Rw["pelvis"], np.array([0.11 * g, 0.165 * g, 0.11]) * s, legs)
    # neck and head
    neck_top = P["neck"] + Rw["neck"] @ (np.array([0, 0, 0.08]) * s)
    geoms.append(GeomSpec(f"{prefix}/neck", "capsule", (0.05 * s * min(g, 1.1),), fromto=tuple(np.r_[P["neck"] - Rw["chest"] @ np.array([0, 0, 0.04 * s]), neck_top]), rgba=skin, kind="person"))
    ell("head", P["head"], Rw["neck"], np.array([0.1, 0.08, 0.115]) * s, skin)
    ell("nose", P["head"] + Rw["neck"] @ (np.array([0.095, 0, -0.01]) * s), Rw["neck"], np.array([0.025, 0.015, 0.03]) * s, skin)
    if app.helmet is not None:
        ell("helmet", P["head"] + Rw["neck"] @ (np.array([-0.005, 0, 0.045]) * s), Rw["neck"], np.array([0.125, 0.105, 0.085]) * s, _rgba(app.helmet))
    else:
        ell("hair", P["head"] + Rw["neck"] @ (np.array([-0.02, 0, 0.03]) * s), Rw["neck"], np.array([0.1, 0.086, 0.1]) * s, _rgba(app.hair))
        if app.long_hair:
            ell("hair_back", P["head"] + Rw["neck"] @ (np.array([-0.06, 0, -0.06]) * s), Rw["neck"], np.array([0.06, 0.085, 0.12]) * s, _rgba(app.hair))
    # shoulders (the silhouette's width at the top of the torso)
    cap("shoulders", "l_shoulder", "r_shoulder", 0.06 * s * g, cloth)
    # arms
    for side in ("l", "r"):
        cap(f"{side}_upper_arm", f"{side}_shoulder", f"{side}_elbow", 0.05 * s * g, cloth)
        cap(f"{side}_forearm", f"{side}_elbow", f"{side}_wrist", 0.04 * s * g, cloth if app.long_sleeves else skin)
        cap(f"{side}_hand", f"{side}_wrist", f"{side}_hand", 0.035 * s, skin)
        cap(f"{side}_thigh", f"{side}_hip", f"{side}_knee", 0.075 * s * g, legs)
        cap(f"{side}_shin", f"{side}_knee", f"{side}_ankle", 0.055 * s * g, legs)
        cap(f"{side}_foot", f"{side}_ankle", f"{side}_toe", 0.045 * s, _rgba(app.shoes))
    if app.shirt in [tuple(c) for c in HIVIS]:
        # reflective stripes of the high-visibility jacket
        for k, z in enumerate((0.05, 0.22)):
            c = P["waist"] + Rw["waist"] @ (np.array([0, 0, z]) * s)
            ell(f"stripe{k}", c, Rw["waist"], np.array([0.118 * g, 0.178 * g, 0.02]) * s, (0.85, 0.85, 0.8, 1.0))
    zmin = min(gm.lowest_z() for gm in geoms)
    geoms = [gm.shifted(-zmin) for gm in geoms]
    keypoints = {
        "head": P["head"] - np.array([0, 0, zmin]),
        "pelvis": P["pelvis"] - np.array([0, 0, zmin]),
        "feet": 0.5 * (P["l_ankle"] + P["r_ankle"]) - np.array([0, 0, zmin]),
    }
    return geoms, keypoints


def place(geoms: list[GeomSpec], keypoints: dict, x: float, y: float, z: float, yaw: float) -> tuple[list[GeomSpec], dict]:
    """Rotate the person by ``yaw`` about z and move its origin to (x, y, z)."""
    R = rot_z(yaw)
    t = np.array([x, y, z])
    out = []
    for gm in geoms:
        if gm.fromto is not None:
            a = R @ np.asarray(gm.fromto[:3]) + t
            b = R @ np.asarray(gm.fromto[3:]) + t
            out.append(GeomSpec(gm.name, gm.type, gm.size, fromto=tuple(np.r_[a, b]), rgba=gm.rgba, kind=gm.kind, owner=gm.owner))
        else:
            Rg = R if gm.R is None else R @ gm.R
            out.append(GeomSpec(gm.name, gm.type, gm.size, pos=tuple(R @ np.asarray(gm.pos) + t), R=Rg, rgba=gm.rgba, kind=gm.kind, owner=gm.owner))
    kp = {k: R @ v + t for k, v in keypoints.items()}
    return out, kp


__all__ = ["POSES", "Appearance", "person_geoms", "place", "pose_rotations", "forward_kinematics", "rot_x"]
