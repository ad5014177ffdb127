"""ONNX models with a JSON description beside them (``MODEL.onnx`` + ``MODEL.json``): written
atomically from PyTorch, run with ONNX Runtime (a robot needs no PyTorch)."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np


class OnnxModel:
    """An ONNX file run by ONNX Runtime on the CPU (``threads`` intra-op threads; 0: one per core).
    Its single input takes an NCHW float32 blob; :meth:`run` gives the named outputs."""

    def __init__(self, path: str | Path, threads: int = 0, inputs: list[str] | None = None, outputs: list[str] | None = None):
        import onnxruntime as ort

        from sarbot.victims.checks import first_line, input_file

        input_file(path, "ONNX model", expected="an ONNX model file")
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads
        opts.log_severity_level = 3  # errors only
        # no busy-waiting between runs: the cascades need the cores right after the network
        opts.add_session_config_entry("session.intra_op.allow_spinning", "0")
        try:
            self._session = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
        except Exception as e:  # ONNX Runtime's own exception types: a corrupt or foreign file
            raise ValueError(f"{path}: not a model ONNX Runtime can run ({first_line(e)})") from None
        self.input = self._session.get_inputs()[0].name
        have_in = [i.name for i in self._session.get_inputs()]
        have_out = [o.name for o in self._session.get_outputs()]
        if (inputs is not None and have_in != list(inputs)) or (outputs is not None and not set(outputs) <= set(have_out)):
            raise ValueError(f"{path}: a model with inputs {have_in} and outputs {have_out}; expected inputs {list(inputs or have_in)} "
                             f"and outputs {list(outputs or have_out)} (another kind of model, or its .json belongs to another)")

    def run(self, outputs: list[str], blob: np.ndarray) -> list[np.ndarray]:
        """The named outputs for an (N, C, H, W) float32 input."""
        return self._session.run(outputs, {self.input: np.ascontiguousarray(blob, np.float32)})


def write_model(net, example, out: Path, inputs: list[str], outputs: list[str], meta: dict,
                dynamic_axes: dict | None = None) -> None:
    """Export a PyTorch module (``example``: an input tensor) to ``out`` and ``meta`` to ``out.json``, atomically
    (both written under temporary names first; a failed export leaves neither half)."""
    import torch

    from sarbot.victims.checks import atomic_path

    net.eval()
    with atomic_path(out) as tmp, atomic_path(out.with_suffix(".json")) as tmp_meta:
        with warnings.catch_warnings():  # the TorchScript exporter: no onnxscript needed, and OpenCV reads opset 13
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.onnx.export(net, example, str(tmp), input_names=inputs, output_names=outputs, opset_version=13,
                              dynamo=False, dynamic_axes=dynamic_axes)
        tmp_meta.write_text(json.dumps(meta, indent=1), encoding="utf-8")


def read_model(path: str | Path, what: str, want: dict, inputs: list[str] | None = None,
               outputs: list[str] | None = None) -> tuple[dict, OnnxModel]:
    """(description, :class:`OnnxModel`) of ``path``; a missing file, a description that is not a JSON
    object or whose ``want`` keys differ, or a model without the ``inputs`` and ``outputs`` named is an
    error naming ``what``, the file and the keys."""
    from sarbot.victims.checks import read_json

    p = Path(path)
    side = p.with_suffix(".json")
    if p.is_dir():
        raise ValueError(f"{what} {p}: is a folder; expected an ONNX model file")
    if not p.is_file() or not side.is_file():
        raise FileNotFoundError(f"{what} {p} or its {side.name} is missing: no such file {side if p.is_file() else p}; "
                                f"expected MODEL.onnx with MODEL.json beside it")
    meta = read_json(side, f"{what} description")
    bad = {k: meta.get(k) for k, v in want.items() if meta.get(k) != v}
    if bad:
        said = ", ".join(f"{k} {v}" for k, v in bad.items())
        raise ValueError(f"{side}: {said}; this sarbot's {what} needs " + ", ".join(f"{k} {v}" for k, v in want.items()))
    return meta, OnnxModel(p, inputs=inputs, outputs=outputs)
