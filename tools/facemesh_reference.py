"""TFLite's own outputs for the face models on a fixed input pattern.

A development script (not used by the tests): `crates/facemesh/src/tflite.rs`'s
`outputs_match_tflite_runtime` test holds the numbers it prints, so that our interpreter is
checked against TFLite's. Run with PyPI's `tflite-runtime` (2.14) and `numpy<2`:

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install "numpy<2" tflite-runtime
    /tmp/venv/bin/python tools/facemesh_reference.py
"""
import numpy as np
import tflite_runtime.interpreter as tfl


def run(path, shape, lo, hi):
    it = tfl.Interpreter(model_path=path)
    it.allocate_tensors()
    i = np.arange(int(np.prod(shape)), dtype=np.float64)
    # The pattern of the Rust test's `pattern(n, lo, hi)`.
    x = lo + (hi - lo) * (0.5 + 0.5 * np.sin(i * 0.0137) * np.cos(i * 0.00071))
    it.set_tensor(it.get_input_details()[0]["index"], x.astype(np.float32).reshape(shape))
    it.invoke()
    for d in it.get_output_details():
        y = it.get_tensor(d["index"]).ravel().astype(np.float64)
        print(d["name"], "sum", y.sum(), "abs", np.abs(y).sum(), "first", y[:4].tolist())


run("assets/mediapipe/face_detection_short_range.tflite", (1, 128, 128, 3), -1.0, 1.0)
run("assets/mediapipe/face_landmark.tflite", (1, 192, 192, 3), 0.0, 1.0)
