#!/usr/bin/python3
"""Draw an LWIR frame (preview/I_NNNNNN.png) with its COCO ground truth (green) and the
detections of `raysense detect --model` (red, score >= --min-score), side by side with the
polarisation preview (preview/pol_NNNNNN.png), for documentation pictures (recognition/README.md).
  /usr/bin/python3 scripts/draw_lwir_detections.py LWIR_SEQ_DIR FRAME DETECTIONS.json OUT.png
Detection boxes use the RADIATE convention (position [x, y, w, h] = upper-left corner of the
unrotated box, rotation in degrees), in superpixels; COCO boxes are [x, y, w, h]."""
import argparse
import json
import os

import cv2
import numpy as np


def corners(pos, rot_deg):
    x, y, w, h = pos
    return cv2.boxPoints(((x + w / 2, y + h / 2), (w, h), -rot_deg)).astype(np.int32)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("seq")
    ap.add_argument("frame", type=int)
    ap.add_argument("detections")
    ap.add_argument("out")
    ap.add_argument("--min-score", type=float, default=0.3)
    ap.add_argument("--scale", type=int, default=2, help="upscaling of the 320 x 256 frame")
    a = ap.parse_args()
    s = a.scale
    panels = []
    for name in ("I_", "pol_"):
        img = cv2.imread(os.path.join(a.seq, "preview", "%s%06d.png" % (name, a.frame)))
        img = cv2.resize(img, None, fx=s, fy=s, interpolation=cv2.INTER_NEAREST)
        coco = json.load(open(os.path.join(a.seq, "annotations", "coco.json")))
        for g in coco["annotations"]:
            if g["image_id"] == a.frame:
                x, y, w, h = g["bbox"]
                cv2.rectangle(img, (int(x * s), int(y * s)), (int((x + w) * s), int((y + h) * s)),
                              (0, 255, 0), 1)
        for f in json.load(open(a.detections))["frames"]:
            if f["frame"] != a.frame:
                continue
            for d in f["detections"]:
                if d["score"] >= a.min_score:
                    c = corners([v * s for v in d["position"]], d["rotation"])
                    cv2.polylines(img, [c], True, (0, 0, 255), 2)
        panels.append(img)
    cv2.imwrite(a.out, np.hstack(panels))


if __name__ == "__main__":
    main()
