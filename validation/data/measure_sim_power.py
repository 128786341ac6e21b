#!/usr/bin/env python3
# Simulated bin power of a raysense radar run (DIR/Navtech_Polar_power/*.exr, W per bin, rows =
# range bins of 0.173611 m) in dB over a given noise-bin power: per 5 m block the median and the
# 10 % / 25 % quantiles of 10-column sector medians (as measure_navtech_range_shape.py does on
# real grey levels), the background beyond 17 m (quantiles, fractions over the noise) and the
# strongest returns beyond 2 m.
# Usage: /usr/bin/python3 validation/data/measure_sim_power.py DIR NOISE_BIN_DBW
import glob
import os
import sys

os.environ["OPENCV_IO_ENABLE_OPENEXR"] = "1"
import cv2  # noqa: E402
import numpy as np  # noqa: E402

BIN_M = 0.173611


def main(folder, noise_dbw):
    files = sorted(glob.glob(os.path.join(folder, "Navtech_Polar_power", "*.exr")))
    a = np.stack([cv2.imread(f, cv2.IMREAD_UNCHANGED) for f in files]).astype(float)
    if a.ndim == 4:
        a = a[..., 0]
    db = 10 * np.log10(np.maximum(a, 1e-30)) - noise_dbw
    print("%s: %d frames, dB over the noise bin %.2f dBW" % (folder, a.shape[0], noise_dbw))
    print("block     median  sector-q10 sector-q25")
    for r0 in range(5, 100, 5):
        blk = db[:, int(r0 / BIN_M):int((r0 + 5) / BIN_M), :]
        sec = np.sort([np.median(blk[f, :, c:c + 10])
                       for f in range(blk.shape[0]) for c in range(0, blk.shape[2], 10)])
        print("%3d-%3d m %6.2f %10.2f %10.2f" % (r0, r0 + 5, np.median(blk), sec[len(sec) // 10],
                                                 sec[len(sec) // 4]))
    bg = db[:, int(17 / BIN_M):, :].ravel()
    qs = [10, 25, 50, 75, 90, 99, 99.9, 99.99]
    print("beyond 17 m, quantiles %s: %s" % ("/".join(str(q) for q in qs),
                                              " ".join("%.1f" % x for x in np.percentile(bg, qs))))
    print("beyond 17 m, fraction over the noise bin by 3/10/20/30/40 dB: %s" %
          " ".join("%.3f" % np.mean(bg > t) for t in (3, 10, 20, 30, 40)))
    near = db[:, int(2 / BIN_M):, :]
    print("beyond 2 m: q99.99 %.1f, max %.1f, median over columns of the column max %.1f dB" %
          (np.percentile(near, 99.99), near.max(), np.median(near.max(axis=1))))


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
