#!/usr/bin/env python3
import json, random, sys
# Usage: tools/avsr_pairs.py OUT/avsr_table.json "AV-X" "AV-Y"
# Paired bootstrap 95 % interval of the per-utterance test WER difference between two rows of an
# `avsr` table (avsr_table.json), at one SNR column.
t = json.load(open(sys.argv[1])); a, b = sys.argv[2], sys.argv[3]
rows = {r["system"]: r for r in t["rows"]}
for c, snr in enumerate(t["snrs_db"]):
    wa = [100 * e / n for e, n in rows[a]["cells"][c]["test_utterances"]]
    wb = [100 * e / n for e, n in rows[b]["cells"][c]["test_utterances"]]
    d = [x - y for x, y in zip(wa, wb)]
    rng = random.Random(0)
    ms = sorted(sum(rng.choice(d) for _ in d) / len(d) for _ in range(10000))
    print(f"{a} - {b} at {snr} dB: {sum(d)/len(d):+.1f} [{ms[250]:+.1f}, {ms[9750]:+.1f}]")
