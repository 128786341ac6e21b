#!/usr/bin/env python3
# Grey-level spread inside the darkest sectors of RADIATE Navtech polar frames (shadow, open sky:
# receiver noise, plus whatever clutter is left there) against the whole background beyond 17 m.
# Sectors are 5 m x 10 columns from 17 m; the darkest 10 % (by median) are pooled. For noise
# averaged over L looks the pixel quantiles in dB relative to the median are fixed
# (printed for L = 1, 2, 4), so the pooled spread divided by the grey scale says how many looks the
# noise has, if the darkest sectors hold noise only (the zero clip at grey 0 cuts the lowest ones).
# Usage: /usr/bin/python3 validation/data/measure_navtech_shadow_looks.py DIR [FIRST-LAST]
import glob
import os
import sys

import cv2
import numpy as np

BIN_M = 0.173611
QS = [10, 25, 50, 75, 90]


def gamma_quantiles_db(looks):
    x = np.random.default_rng(1).gamma(looks, 1.0 / looks, 1_000_000)
    d = 10 * np.log10(x)
    return np.percentile(d, QS) - np.median(d)


def main(folder, frames):
    files = sorted(glob.glob(os.path.join(folder, "*.png")))
    a = np.stack([cv2.imread(f, cv2.IMREAD_GRAYSCALE)
                  for f in files[frames[0] - 1:frames[1]]]).astype(float)
    r0 = int(17 / BIN_M)
    sectors = []
    for f in range(a.shape[0]):
        for r in range(r0, a.shape[1] - 28, 29):  # 29 bins = 5.03 m
            for c in range(0, a.shape[2], 10):
                s = a[f, r:r + 29, c:c + 10]
                sectors.append((np.median(s), s.ravel()))
    sectors.sort(key=lambda t: t[0])
    dark = np.concatenate([s for _, s in sectors[:len(sectors) // 10]])
    # Each dark sector relative to its own median (removes the spread between sector levels).
    dark_rel = np.concatenate([s - m for m, s in sectors[:len(sectors) // 10]])
    bg = a[:, r0:, :].ravel()
    print("frames %d-%d of %s, %d dark sectors of %d" % (frames[0], frames[1], folder,
                                                        len(sectors) // 10, len(sectors)))
    print("pixels            q10   q25   q50   q75   q90  zeros%   (grey)")
    for name, v in (("darkest 10 %", dark), ("background", bg)):
        q = np.percentile(v, QS)
        print("%-14s %s  %5.2f" % (name, " ".join("%5.1f" % x for x in q), 100 * np.mean(v == 0)))
    print("relative to the median, dB at 2.8 / 3.16 grey per dB:")
    for name, v in (("darkest 10 %", dark), ("background", bg)):
        q = np.percentile(v, QS) - np.median(v)
        for s in (2.8, 3.16):
            print("%-14s %4.2f %s" % (name, s, " ".join("%5.1f" % (x / s) for x in q)))
    for s in (2.8, 3.16):
        q = np.percentile(dark_rel, QS)
        print("%-14s %4.2f %s" % ("dark, own med.", s, " ".join("%5.1f" % (x / s) for x in q)))
    for looks in (1, 2, 4):
        print("noise, %d look%s    %s" % (looks, "s" if looks > 1 else " ",
                                          " ".join("%5.1f" % x for x in gamma_quantiles_db(looks))))


if __name__ == "__main__":
    rng = sys.argv[2].split("-") if len(sys.argv) > 2 else ("1", "5")
    main(sys.argv[1], (int(rng[0]), int(rng[1])))
