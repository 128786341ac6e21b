#!/usr/bin/python3
"""Paired bootstrap over the held-out test sequences of the POL-LWIR stack experiment
(scripts/learned_detector_experiments.sh, PART=lwir): resample the sequences with replacement
(the same sample for every stack), score each stack's detections with `raysense eval` (pooled
AP@0.5, all-point), and print 95 % intervals of each AP and of the differences between stacks.
It measures the test set's sampling uncertainty only; the training seed's is not in it.
  /usr/bin/python3 scripts/lwir_stack_bootstrap.py RAYSENSE LW_DIR REPLICATES"""
import json, os, random, subprocess, sys, tempfile
rs, lw, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
test = os.path.join(lw, "test")
seqs = sorted(d for d in os.listdir(test) if os.path.isdir(os.path.join(test, d)))
stacks = ["I", "IQU", "IPphi"]
def ap(st, sample):
    out = tempfile.mktemp(suffix=".json")
    cmd = [rs, "-q", "eval", "--iou", "0.5", "-o", out, "--pred"] + \
          [os.path.join(lw, "det_" + st, s + ".json") for s in sample] + ["--gt"] + [os.path.join(test, s) for s in sample]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    v = json.load(open(out))["ap_all_point"]; os.remove(out); return v
rng = random.Random(1)
res = {st: [] for st in stacks}
for _ in range(reps):
    sample = [rng.choice(seqs) for _ in seqs]  # sequences with replacement, same for every stack
    for st in stacks: res[st].append(ap(st, sample))
def ci(v):
    v = sorted(v); return v[int(0.025 * len(v))], v[int(0.975 * len(v)) - 1]
for st in stacks: print("AP@0.5 %-5s 95%% interval [%.3f, %.3f]" % ((st,) + ci(res[st])))
for a, b in [("IQU", "I"), ("IPphi", "I"), ("IPphi", "IQU")]:
    d = [x - y for x, y in zip(res[a], res[b])]
    print("%s - %s: 95%% interval [%+.3f, %+.3f], share > 0: %.2f" % ((a, b) + ci(d) + (sum(x > 0 for x in d) / len(d),)))
