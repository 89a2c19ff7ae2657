#!/usr/bin/python3
"""The style examples of assets/styles/ (A : A' pairs for example-based
shading, SPEC section 6), made from the shared style sets.

Usage: scripts/make-style-examples.py [--shared DIR] [--out DIR]

  --shared DIR  the shared style folder holding stylit/ and hatching-tam/
                (default /work/shared/styles)
  --out DIR     where the PNGs go (default assets/styles)

Writes:
  stylit-sphere-style.png   A': the StyLit artist's drawing (source_style)
  stylit-sphere-source.png  A:  its full global-illumination render
                            (source_fullgi)
  stylit-figure-target.png  B:  the target model's render (target_fullgi),
                            the same pass as the A above
      all three halved from 1200 x 912 to 600 x 456 with cv2.INTER_AREA
      (each output pixel the mean of a 2 x 2 block).
  hatching-sphere-source.png  A:  a Lambert-shaded sphere on white, light
                              from the upper left, 512 x 512, grey
  hatching-pencil-style.png   A': that sphere drawn with the six pencil
                              tones of hatching-tam
  hatching-comic-style.png    A': the same with the six comic screentones

Tone maps: each tone image is tiled (256 x 256 tiles from the top-left
corner); white paper counts as a seventh, lightest tone. A pixel of the
sphere takes the two neighbouring tones whose mean brightness brackets the
brightness of A there and blends them linearly, so the local mean of A'
follows A (darker than the darkest tone: the darkest tone). Comic tones
carry alpha and are composited over white first. The sphere's rim is
antialiased (coverage from 4 x 4 supersampling) and A' gets a thin dark
outline, drawn with cv2.circle (LINE_AA, subpixel centre and radius).

Nothing random and nothing from the clock goes in: running it again gives
byte-identical files (with the same OpenCV, libpng and zlib; PNGs are
written with compression level 9).
"""
import argparse
import os
import sys

import cv2
import numpy as np

SIZE = 512          # the hatching pair, square
RADIUS = 200.0      # sphere radius in pixels
# Coordinates put pixel i's centre at i, as cv2 draws: 255.5 is the middle.
CENTRE = (255.5, 255.5)
LIGHT = np.array([-1.0, 1.0, 1.2])  # x right, y up, z towards the viewer
AMBIENT = 0.12      # brightness of the unlit side, 0..1
SUPERSAMPLE = 4
OUTLINE_GREY = {"pencil": 50, "comic": 0}
OUTLINE_WIDTH = 2   # pixels, antialiased
PNG = [cv2.IMWRITE_PNG_COMPRESSION, 9]


def write(path, image):
    if not cv2.imwrite(path, image, PNG):
        sys.exit(f"could not write {path}")
    print(f"{path}: {image.shape[1]} x {image.shape[0]}, {os.path.getsize(path)} bytes")


def read(path, flags=cv2.IMREAD_UNCHANGED):
    image = cv2.imread(path, flags)
    if image is None:
        sys.exit(f"could not read {path}")
    return image


def stylit(shared, out):
    for name, out_name in (("source_style", "stylit-sphere-style"),
                           ("source_fullgi", "stylit-sphere-source"),
                           ("target_fullgi", "stylit-figure-target")):
        image = read(os.path.join(shared, "stylit", name + ".png"), cv2.IMREAD_COLOR)
        h, w = image.shape[:2]
        half = cv2.resize(image, (w // 2, h // 2), interpolation=cv2.INTER_AREA)
        write(os.path.join(out, out_name + ".png"), half)


def sphere():
    """Brightness (0..1, float64) of the Lambert sphere at each pixel centre,
    the sphere's coverage of each pixel (0..1), and the inside mask of the
    pixel centres."""
    light = LIGHT / np.linalg.norm(LIGHT)

    def shade(n):
        c = (np.arange(n * SIZE, dtype=np.float64) + 0.5) / n - 0.5
        x = (c[None, :] - CENTRE[0]) / RADIUS
        y = (CENTRE[1] - c[:, None]) / RADIUS
        r2 = x * x + y * y
        inside = r2 <= 1.0
        z = np.sqrt(np.clip(1.0 - r2, 0.0, None))
        lambert = np.clip(x * light[0] + y * light[1] + z * light[2], 0.0, None)
        return AMBIENT + (1.0 - AMBIENT) * lambert, inside

    fine, fine_inside = shade(SUPERSAMPLE)
    s = SUPERSAMPLE
    coverage = fine_inside.reshape(SIZE, s, SIZE, s).mean(axis=(1, 3))
    # A is rendered over white at the fine grid and box-filtered down.
    over_white = np.where(fine_inside, fine, 1.0).reshape(SIZE, s, SIZE, s).mean(axis=(1, 3))
    centre, _ = shade(1)
    return over_white, centre, coverage


def tones(shared, kind):
    folder, ext = {"pencil": ("Pencil-Like-Stroke", "jpg"),
                   "comic": ("Comic-Like-Tone", "png")}[kind]
    out = []
    for i in range(6):
        tone = read(os.path.join(shared, "hatching-tam", folder, f"hatch{i}.{ext}"))
        if tone.ndim == 2:
            grey = tone.astype(np.float64)
        elif tone.shape[2] == 4:
            alpha = tone[..., 3].astype(np.float64) / 255.0
            grey = cv2.cvtColor(tone[..., :3], cv2.COLOR_BGR2GRAY).astype(np.float64)
            grey = grey * alpha + 255.0 * (1.0 - alpha)
        else:
            grey = cv2.cvtColor(tone, cv2.COLOR_BGR2GRAY).astype(np.float64)
        reps = (-(-SIZE // grey.shape[0]), -(-SIZE // grey.shape[1]))
        out.append(np.tile(grey, reps)[:SIZE, :SIZE])
    paper = np.full((SIZE, SIZE), 255.0)
    ladder = [paper] + out
    means = np.array([t.mean() for t in ladder])
    if not np.all(np.diff(means) < 0):
        sys.exit(f"{kind} tones are not ordered light to dark: means {means}")
    return np.stack(ladder), means


def hatched(shade, ladder, means):
    """Each pixel blended from the two tones whose means bracket 255 * shade."""
    target = np.clip(255.0 * shade, means[-1], means[0])
    # means fall; np.interp wants rising x, so interpolate on the reversed ladder.
    level = np.interp(target, means[::-1], np.arange(len(means))[::-1].astype(np.float64))
    lo = np.floor(level).astype(int)
    hi = np.minimum(lo + 1, len(means) - 1)
    t = level - lo
    rows, cols = np.indices(shade.shape)
    return ladder[lo, rows, cols] * (1.0 - t) + ladder[hi, rows, cols] * t


def outline(image, grey):
    shift = 8  # cv2 fixed point: 8 fractional bits
    f = 1 << shift
    centre = (int(round(CENTRE[0] * f)), int(round(CENTRE[1] * f)))
    cv2.circle(image, centre, int(round(RADIUS * f)), int(grey), OUTLINE_WIDTH, cv2.LINE_AA, shift)


def hatching(shared, out):
    over_white, centre, coverage = sphere()
    source = np.clip(np.rint(255.0 * over_white), 0, 255).astype(np.uint8)
    write(os.path.join(out, "hatching-sphere-source.png"), source)
    for kind in ("pencil", "comic"):
        ladder, means = tones(shared, kind)
        drawn = hatched(centre, ladder, means)
        style = coverage * drawn + (1.0 - coverage) * 255.0
        style = np.clip(np.rint(style), 0, 255).astype(np.uint8)
        outline(style, OUTLINE_GREY[kind])
        write(os.path.join(out, f"hatching-{kind}-style.png"), style)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--shared", default="/work/shared/styles")
    p.add_argument("--out", default=os.path.normpath(os.path.join(here, "..", "assets", "styles")))
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    stylit(a.shared, a.out)
    hatching(a.shared, a.out)


if __name__ == "__main__":
    main()
