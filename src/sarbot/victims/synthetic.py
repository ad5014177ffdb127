"""Synthetic victim data (benchmarks and tests): textured ground with dark lying bodies and distractors."""

from __future__ import annotations

import cv2
import numpy as np


def textured(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    """Smooth random texture, grey levels ~60..200 (std well above OpenCV's variance gate)."""
    base = rng.normal(128, 40, (h // 4 + 2, w // 4 + 2))
    img = cv2.resize(base, (w, h), interpolation=cv2.INTER_CUBIC) + rng.normal(0, 12, (h, w))
    return np.clip(img, 0, 255).astype(np.uint8)


def draw_body(img: np.ndarray, x: int, y: int, w: int, h: int, head_left: bool = True) -> None:
    """A lying body in box (x, y, w, h): dark torso and legs, a bright head at one end."""
    cy = y + h // 2
    cv2.ellipse(img, (x + w // 2, cy), (int(w * 0.42), max(1, int(h * 0.35))), 0, 0, 360, 30, -1)
    hx = x + int(w * 0.1) if head_left else x + w - int(w * 0.1)
    cv2.circle(img, (hx, cy), max(1, int(h * 0.4)), 235, -1)


def make_yolo_dataset(root, n_images: int = 12, seed: int = 0, size=(160, 120), distractors: int = 6):
    """A YOLO dataset: images with 1–2 bodies each (class 0 head-left, 1 head-right), a few without."""
    rng = np.random.default_rng(seed)
    (root / "images").mkdir(parents=True)
    (root / "labels").mkdir()
    (root / "classes.txt").write_text("head-left\nhead-right\n")
    W, H = size
    for i in range(n_images):
        img = textured(rng, H, W)
        for k in range(distractors):  # distractors: dark blobs and bright spots that are not bodies
            if k % 3 == 2:  # a headless or two-headed "body": close to the real thing
                bw = int(rng.integers(20, 50))
                x, y = int(rng.integers(0, W - bw)), int(rng.integers(0, H - bw // 3))
                draw_body(img, x, y, bw, bw // 3, bool(rng.random() < 0.5))
                cv2.circle(img, (x + bw // 2, y + bw // 6), max(1, bw // 8), int(rng.integers(0, 255)), -1)
                continue
            cx, cy = int(rng.integers(0, W)), int(rng.integers(0, H))
            ax = (int(rng.integers(3, 20)), int(rng.integers(2, 8)))
            cv2.ellipse(img, (cx, cy), ax, float(rng.uniform(0, 180)), 0, 360, int(rng.integers(10, 60)), -1)
            cv2.circle(img, (int(rng.integers(0, W)), int(rng.integers(0, H))), int(rng.integers(2, 5)), int(rng.integers(200, 255)), -1)
        lines = []
        if i % 4 != 3:
            for k in range(int(rng.integers(1, 3))):
                bw = int(rng.integers(30, 50))
                bh = bw // 3
                x = int(rng.integers(2, W - bw - 2))
                y = int(rng.integers(2 + k * 55, min(H - bh - 2, 50 + k * 55)))
                left = bool(rng.random() < 0.5)
                draw_body(img, x, y, bw, bh, left)
                lines.append(f"{0 if left else 1} {(x + bw / 2) / W:.6f} {(y + bh / 2) / H:.6f} {bw / W:.6f} {bh / H:.6f}")
        cv2.imwrite(str(root / "images" / f"{i:04d}.png"), img)
        (root / "labels" / f"{i:04d}.txt").write_text("".join(s + "\n" for s in lines))
    return root
