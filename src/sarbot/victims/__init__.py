"""Victim detection (SPEC §2, chapter §4.3): our own Haar-cascade trainer that writes
OpenCV's cascade XML, the fused detector, tracking and victim positions.

Modules: ``integral`` (upright and 45° integral images), ``features`` (Haar feature
sets BASIC/CORE/ALL, OpenCV's normalisation), ``cascade`` (the model and an
evaluator that decides windows exactly as ``cv2.CascadeClassifier`` does), ``xml``
(OpenCV cascade XML), ``boost`` (Gentle/Discrete AdaBoost with stumps), ``data``
(YOLO datasets, positive and background windows), ``train`` (the cascade trainer),
``detect`` (the fused detector), ``track`` (k-of-n tracking and positions),
``evaluate`` and ``commands`` (``sarbot victims ...``).
"""
