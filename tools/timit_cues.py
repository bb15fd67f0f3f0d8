#!/usr/bin/env python3
"""TIMIT hand-labelled phones → `--phones` label files, and cue tracks scored against them.

    tools/timit_cues.py labels UTT.phn > UTT.lab
        TIMIT's 61 phones (sample times at 16 kHz) as `start end phone` lines in seconds, in the
        39 CMU phones plus `sil`: a stop closure (bcl pcl dcl tcl gcl kcl) joins the release it
        precedes (bcl b → one B over both) and stands for its stop when unreleased; h#, pau, epi
        are sil; ix→IH, ax/ax-h→AH, axr→ER, ux→UW, el→L, em→M, en→N, eng→NG, nx→N, dx→D,
        hv→HH; a glottal stop q is dropped, its time given to the phone before it.

    tools/timit_cues.py bench DIR [--bin target/release/mouthsync] [--mode phones|none|dialog]
                        [--speakers dr1,dr2] [--cues-dir DIR_OF_SPEAKER_UTT.tsv] [-v]
        Runs `mouthsync cues` on every SPEAKER/UTT.wav of a TIMIT-layout directory (with the
        converted true phones for `--mode phones`, the sentence for `--mode dialog`), or reads
        another tool's cue files (`--cues-dir`, Rhubarb's TSV named SPEAKER_UTT.tsv), and scores
        per speaker:
          closures  bilabial events (m, em, b or p with its closure) during which a frame shows
                    A or X (frames sampled at their 10 ms centres; an event shorter than one
                    frame is sampled at its middle);
          open      open vowels (aa ae ah ao aw ay) shown C, D or E at more than half their
                    frames;
          r         Pearson r, over every 10 ms frame of the labelled span, of the cues'
                    openness (Shape::openness) with a phone-derived openness (OPENNESS below);
          stray A   the share of speech frames away from any bilabial (more than 15 ms from
                    one, silence not counted) shown A: closed lips where none close.
"""

import argparse
import math
import os
import subprocess
import sys
import tempfile

RATE = 16000.0

CLOSURES = {"bcl": "b", "pcl": "p", "dcl": "d", "tcl": "t", "gcl": "g", "kcl": "k"}
# A closure may also precede an affricate released from the same place.
RELEASES = {"bcl": {"b"}, "pcl": {"p"}, "dcl": {"d", "jh"}, "tcl": {"t", "ch"},
            "gcl": {"g"}, "kcl": {"k"}}
FOLD = {"h#": "sil", "pau": "sil", "epi": "sil", "ix": "ih", "ax": "ah", "ax-h": "ah",
        "axr": "er", "ux": "uw", "el": "l", "em": "m", "en": "n", "eng": "ng", "nx": "n",
        "dx": "d", "hv": "hh"}

# Openness of the mouth during each TIMIT phone, 0 closed – 1 wide open: open vowels widest,
# then mid and close vowels; consonants slightly open, lips-together phones closed.
OPENNESS = {
    "aa": 1.0, "ae": 0.9, "aw": 0.9, "ay": 0.9, "ah": 0.75, "ao": 0.8,
    "eh": 0.65, "ey": 0.55, "oy": 0.6, "ow": 0.5, "er": 0.4, "axr": 0.4,
    "ih": 0.4, "ix": 0.35, "ax": 0.4, "ax-h": 0.3, "uh": 0.35, "iy": 0.3,
    "uw": 0.25, "ux": 0.25, "hh": 0.5, "hv": 0.5, "l": 0.45, "el": 0.45,
    "r": 0.3, "w": 0.15, "y": 0.25, "f": 0.15, "v": 0.15, "th": 0.25, "dh": 0.25,
    "s": 0.2, "z": 0.2, "sh": 0.2, "zh": 0.2, "ch": 0.2, "jh": 0.2,
    "t": 0.25, "d": 0.25, "k": 0.3, "g": 0.3, "n": 0.25, "ng": 0.3, "en": 0.25,
    "eng": 0.3, "nx": 0.25, "dx": 0.25, "q": 0.3,
    "tcl": 0.2, "dcl": 0.2, "kcl": 0.25, "gcl": 0.25,
    "m": 0.0, "em": 0.0, "b": 0.0, "p": 0.0, "bcl": 0.0, "pcl": 0.0,
    "h#": 0.0, "pau": 0.0, "epi": 0.0,
}
OPENNESS_SHAPE = {"A": 0.0, "X": 0.0, "B": 0.25, "C": 0.6, "D": 1.0, "E": 0.45, "F": 0.25,
                  "G": 0.15, "H": 0.7}
OPEN_VOWELS = {"aa", "ae", "ah", "ao", "aw", "ay"}


def read_phn(path):
    out = []
    with open(path) as f:
        for line in f:
            p = line.split()
            if len(p) >= 3:
                out.append((int(p[0]), int(p[1]), p[2]))
    return out


def to_labels(phn):
    """[(start_s, end_s, PHONE)] in CMU phones plus sil."""
    out = []
    i = 0
    while i < len(phn):
        a, b, p = phn[i]
        if p == "q":
            if out:
                out[-1][1] = b
            elif i + 1 < len(phn):
                phn[i + 1] = (a, phn[i + 1][1], phn[i + 1][2])
            i += 1
            continue
        if p in CLOSURES:
            if i + 1 < len(phn) and phn[i + 1][2] in RELEASES[p]:
                b, p = phn[i + 1][1], phn[i + 1][2]
                i += 1
            else:
                p = CLOSURES[p]
        p = FOLD.get(p, p)
        name = "sil" if p == "sil" else p.upper()
        if out and out[-1][2] == name == "sil":
            out[-1][1] = b
        else:
            out.append([a, b, name])
        i += 1
    return [(a / RATE, b / RATE, p) for a, b, p in out]


def write_labels(labels, f):
    for a, b, p in labels:
        f.write(f"{a:.4f} {b:.4f} {p}\n")


def read_tsv(text):
    cues = []
    for line in text.splitlines():
        p = line.split()
        if len(p) >= 2:
            cues.append((float(p[0]), p[1]))
    return cues


def shape_at(cues, t):
    s = "X"
    for start, shape in cues:
        if start <= t + 1e-9:
            s = shape
        else:
            break
    return s


def frame_times(a, b):
    """Centres of the 10 ms frames in [a, b); the middle when none falls inside."""
    k0 = math.ceil(a * 100 - 0.5)
    ts = [(k + 0.5) / 100 for k in range(k0, k0 + 1000) if a <= (k + 0.5) / 100 < b]
    return ts or [(a + b) / 2]


def bilabial_events(phn):
    ev = []
    i = 0
    while i < len(phn):
        a, b, p = phn[i]
        if p in ("m", "em"):
            ev.append((a, b, p))
        elif p in ("bcl", "pcl"):
            if i + 1 < len(phn) and phn[i + 1][2] == CLOSURES[p]:
                b = phn[i + 1][1]
                i += 1
            ev.append((a, b, CLOSURES[p]))
        elif p in ("b", "p"):
            ev.append((a, b, p))
        i += 1
    return [(a / RATE, b / RATE, p) for a, b, p in ev]


def pearson(x, y):
    n = len(x)
    if n < 2:
        return float("nan")
    mx, my = sum(x) / n, sum(y) / n
    sxy = sum((u - mx) * (v - my) for u, v in zip(x, y))
    sxx = sum((u - mx) ** 2 for u in x)
    syy = sum((v - my) ** 2 for v in y)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


def score(phn, cues):
    ev = bilabial_events(phn)
    closed = [any(shape_at(cues, t) in ("A", "X") for t in frame_times(a, b)) for a, b, _ in ev]
    vowels = []
    for a, b, p in phn:
        if p in OPEN_VOWELS:
            ts = frame_times(a / RATE, b / RATE)
            shown = sum(shape_at(cues, t) in ("C", "D", "E") for t in ts)
            vowels.append(shown * 2 > len(ts))
    ref, ours = [], []
    for a, b, p in phn:
        for t in frame_times(a / RATE, b / RATE):
            ref.append(OPENNESS.get(p, 0.3))
            ours.append(OPENNESS_SHAPE.get(shape_at(cues, t), 0.0))
    # A shown where no lips close: frames of speech (not a bilabial, its closure or silence)
    # more than one 10 ms frame from any bilabial event (the minimum hold may widen a closure).
    bil = [(a - 0.015, b + 0.015) for a, b, _ in ev]
    stray = [0, 0]
    for a, b, p in phn:
        if p in ("m", "em", "b", "p", "bcl", "pcl", "h#", "pau", "epi"):
            continue
        for t in frame_times(a / RATE, b / RATE):
            if any(x <= t < y for x, y in bil):
                continue
            stray[1] += 1
            stray[0] += shape_at(cues, t) == "A"
    return closed, vowels, pearson(ours, ref), ev, stray


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    lab = sub.add_parser("labels")
    lab.add_argument("phn")
    b = sub.add_parser("bench")
    b.add_argument("dir")
    b.add_argument("--bin", default="target/release/mouthsync")
    b.add_argument("--mode", default="phones", choices=["phones", "none", "dialog"])
    b.add_argument("--speakers", default="")
    b.add_argument("--cues-dir")
    b.add_argument("-v", "--verbose", action="store_true")
    b.add_argument("--extra", default="", help="more arguments for `mouthsync cues`")
    args = ap.parse_args()
    if args.cmd == "labels":
        write_labels(to_labels(read_phn(args.phn)), sys.stdout)
        return
    speakers = sorted(d for d in os.listdir(args.dir)
                      if os.path.isdir(os.path.join(args.dir, d)) and d != "rhubarb")
    if args.speakers:
        want = args.speakers.split(",")
        speakers = [s for s in speakers if any(s.startswith(w) for w in want)]
    tot = {"c": [], "v": [], "r": [], "s": [0, 0]}
    print("speaker\tclosures\topen\tr\tstray A\tutts")
    with tempfile.TemporaryDirectory() as tmp:
        for spk in speakers:
            d = os.path.join(args.dir, spk)
            cs, vs, rs, n = [], [], [], 0
            stray = [0, 0]
            for f in sorted(os.listdir(d)):
                if not f.endswith(".phn"):
                    continue
                utt = f[:-4]
                phn = read_phn(os.path.join(d, f))
                if args.cues_dir:
                    p = os.path.join(args.cues_dir, f"{spk}_{utt}.tsv")
                    if not os.path.exists(p):
                        continue
                    text = open(p).read()
                else:
                    cmd = [args.bin, "cues", os.path.join(d, utt + ".wav")] + args.extra.split()
                    if args.mode == "phones":
                        lp = os.path.join(tmp, f"{spk}_{utt}.lab")
                        with open(lp, "w") as lf:
                            write_labels(to_labels(list(phn)), lf)
                        cmd += ["--phones", lp]
                    elif args.mode == "dialog":
                        words = open(os.path.join(d, utt + ".txt")).read().split(None, 2)[2]
                        tp = os.path.join(tmp, f"{spk}_{utt}.txt")
                        with open(tp, "w") as tf:
                            tf.write(words)
                        cmd += ["--dialog", tp]
                    res = subprocess.run(cmd, capture_output=True, text=True)
                    if res.returncode != 0:
                        print(f"# {spk}/{utt}: skipped ({res.stderr.strip().splitlines()[-1:]})",
                              file=sys.stderr)
                        continue
                    text = res.stdout
                cues = read_tsv(text)
                c, v, r, ev, st = score(phn, cues)
                stray[0] += st[0]
                stray[1] += st[1]
                if args.verbose:
                    missed = [f"{p}@{a:.2f}" for (a, _, p), ok in zip(ev, c) if not ok]
                    print(f"#  {spk}/{utt}: closures {sum(c)}/{len(c)} open {sum(v)}/{len(v)} "
                          f"r {r:.3f} missed {' '.join(missed)}", file=sys.stderr)
                cs += c
                vs += v
                rs.append(r)
                n += 1
            if n == 0:
                continue
            mean = lambda x: sum(x) / max(len(x), 1)
            rr = [x for x in rs if not math.isnan(x)]
            print(f"{spk}\t{mean(cs):.3f} ({sum(cs)}/{len(cs)})\t{mean(vs):.3f} ({sum(vs)}/{len(vs)})"
                  f"\t{mean(rr):.3f}\t{stray[0] / max(stray[1], 1):.3f}\t{n}")
            tot["c"] += cs
            tot["v"] += vs
            tot["r"] += rr
            tot["s"][0] += stray[0]
            tot["s"][1] += stray[1]
    mean = lambda x: sum(x) / max(len(x), 1)
    print(f"all\t{mean(tot['c']):.3f} ({sum(tot['c'])}/{len(tot['c'])})"
          f"\t{mean(tot['v']):.3f} ({sum(tot['v'])}/{len(tot['v'])})\t{mean(tot['r']):.3f}"
          f"\t{tot['s'][0] / max(tot['s'][1], 1):.3f}")


if __name__ == "__main__":
    main()
