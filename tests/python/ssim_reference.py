#!/usr/bin/env python3
"""Independent SSIM for tests/image_metrics_test.cpp: scikit-image's structural_similarity.

Usage: ssim_reference.py WIDTH HEIGHT TRUTH.f32 TEST.f32 [WIDTH HEIGHT TRUTH.f32 TEST.f32 ...]
Each file of a quadruple holds WIDTH*HEIGHT*3 little-endian float32 values, row-major RGB. Prints one SSIM per
pair, one a line, with 17 significant digits. Exit code 3 when numpy or skimage is missing.
"""
import sys

try:
    import numpy as np
    from skimage.metrics import structural_similarity
except ImportError as error:  # the test turns this into a failure with the message
    print(f"ssim_reference.py: {error} (install python3-skimage)", file=sys.stderr)
    sys.exit(3)


def load(path, width, height):
    data = np.fromfile(path, dtype="<f4")
    if data.size != width * height * 3:
        raise SystemExit(f"{path}: {data.size} values, expected {width * height * 3}")
    return data.reshape(height, width, 3).astype(np.float64)


def main():
    arguments = sys.argv[1:]
    if not arguments or len(arguments) % 4 != 0:
        raise SystemExit("ssim_reference.py: arguments come in quadruples WIDTH HEIGHT TRUTH TEST")
    for i in range(0, len(arguments), 4):
        width, height = int(arguments[i]), int(arguments[i + 1])
        truth_path, test_path = arguments[i + 2], arguments[i + 3]
        truth = load(truth_path, width, height)
        test = load(test_path, width, height)
        value = structural_similarity(truth, test, channel_axis=2, data_range=1.0,
                                      gaussian_weights=True, sigma=1.5,
                                      use_sample_covariance=False)
        print(f"{value:.17g}")


if __name__ == "__main__":
    main()
