#!/usr/bin/python3
"""OpenCV's pencil sketch of a photograph, timed: the baseline photic's
from_image benchmark is compared with (docs/photo.md).

Usage: scripts/pencil-sketch-baseline.py PHOTO OUT.png [--width W] [--runs N]

Reads PHOTO (alpha composited over white), resizes it to W pixels wide
(height in proportion; area averaging when shrinking, bicubic when
enlarging, as photic's resizePhotograph), runs
cv2.pencilSketch(sigma_s=60, sigma_r=0.07, shade_factor=0.02) N times
(default 5), writes the grey sketch to OUT.png and prints the median wall
time. Needs python3-opencv (Debian), which scripts/install-deps.sh installs.

Memory is set up as photic-render and photic-bench set it up
(tuneAllocatorForLargeArrays: glibc's mmap threshold at 32 MiB, freed heap
kept), so both time the same OpenCV call the same way: on the machines
Photic is measured on, fresh pages cost ~2.6 ms per MiB, and with glibc's
defaults every large buffer of pencilSketch is faulted in again on each
call (2.5x slower at 2048 px). --plain-malloc keeps glibc's defaults.
"""
import ctypes
import argparse
import math
import statistics
import sys
import time

import cv2
import numpy as np


def tune_allocator():
    libc = ctypes.CDLL("libc.so.6")
    M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
    libc.mallopt(M_MMAP_THRESHOLD, 32 << 20)
    libc.mallopt(M_TRIM_THRESHOLD, 1 << 30)


def read_over_white(path):
    image = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if image is None:
        sys.exit(f"{path}: not an image file OpenCV can read")
    if image.ndim == 2:
        image = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    if image.dtype != np.uint8:
        image = cv2.normalize(image, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    if image.shape[2] == 4:
        alpha = image[:, :, 3:4].astype(np.float64) / 255
        image = (image[:, :, :3] * alpha + 255 * (1 - alpha) + 0.5).astype(np.uint8)
    return image


def resized(image, width):
    h, w = image.shape[:2]
    if width is None or width == w:
        return image
    height = max(1, math.floor(h * width / w + 0.5))
    interpolation = cv2.INTER_AREA if width < w else cv2.INTER_CUBIC
    return cv2.resize(image, (width, height), interpolation=interpolation)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("photo")
    parser.add_argument("out")
    parser.add_argument("--width", type=int)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--plain-malloc", action="store_true")
    args = parser.parse_args()
    if not args.plain_malloc:
        tune_allocator()
    if args.runs < 1 or (args.width is not None and args.width < 1):
        sys.exit("--runs and --width must be at least 1")
    image = resized(read_over_white(args.photo), args.width)
    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        grey, _colour = cv2.pencilSketch(image, sigma_s=60, sigma_r=0.07, shade_factor=0.02)
        times.append(time.perf_counter() - start)
    if not cv2.imwrite(args.out, grey):
        sys.exit(f"{args.out}: cannot write")
    h, w = image.shape[:2]
    print(f"cv2.pencilSketch {w}x{h}: median {1000 * statistics.median(times):.1f} ms of {args.runs} runs "
          f"(OpenCV {cv2.__version__}, {cv2.getNumThreads()} threads)")


if __name__ == "__main__":
    main()
