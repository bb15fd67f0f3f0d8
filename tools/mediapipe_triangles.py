#!/usr/bin/env python3
"""Writes crates/enrol/src/topology.rs: the triangles of MediaPipe's 468-point face mesh and the
loops that bound it (face oval, the two eyes, the mouth's opening), derived from the mesh's
edge list FACEMESH_TESSELATION in the mediapipe 0.10.14 wheel (Apache-2.0):

    pip download mediapipe==0.10.14 --no-deps -d /tmp/mp \
        --platform manylinux_2_17_x86_64 --python-version 3.11 --only-binary=:all:
    unzip -o /tmp/mp/mediapipe-0.10.14-*.whl mediapipe/python/solutions/face_mesh_connections.py -d /tmp/mp
    python3 tools/mediapipe_triangles.py /tmp/mp/mediapipe/python/solutions/face_mesh_connections.py \
        > crates/enrol/src/topology.rs

The edge list has no faces: a triangle is three mutually joined landmarks, less the two
triples (49, 64, 129) and (279, 294, 358) whose three edges each border two other triangles
(not faces: a face's edge borders at most two). What is left is 852 triangles, every inner
edge shared by two and 88 boundary edges in four loops (oval 36, eyes 16 each, mouth 20).
"""
import itertools
import re
import sys
from collections import Counter

src = open(sys.argv[1]).read()
body = re.search(r"FACEMESH_TESSELATION\s*=\s*frozenset\(\[(.*?)\]\)", src, re.S).group(1)
edges = {tuple(sorted((int(a), int(b)))) for a, b in re.findall(r"\((\d+),\s*(\d+)\)", body)}
adj = {}
for a, b in edges:
    adj.setdefault(a, set()).add(b)
    adj.setdefault(b, set()).add(a)
tris = {tuple(sorted((a, b, c))) for a, b in edges for c in adj[a] & adj[b]}
count = Counter(e for t in tris for e in itertools.combinations(t, 2))
tris = sorted(t for t in tris if not all(count[e] == 3 for e in itertools.combinations(t, 2)))
count = Counter(e for t in tris for e in itertools.combinations(t, 2))
assert len(tris) == 852 and set(count.values()) == {1, 2}, (len(tris), Counter(count.values()))
boundary = [e for e, c in count.items() if c == 1]
badj = {}
for a, b in boundary:
    badj.setdefault(a, []).append(b)
    badj.setdefault(b, []).append(a)
loops, seen = [], set()
for start in sorted(badj):
    if start in seen:
        continue
    loop, prev, cur = [start], None, start
    while True:
        seen.add(cur)
        nxt = [v for v in badj[cur] if v != prev][0]
        if nxt == start:
            break
        loop.append(nxt)
        prev, cur = cur, nxt
    loops.append(loop)
loops.sort(key=len, reverse=True)
assert [len(l) for l in loops] == [36, 20, 16, 16], [len(l) for l in loops]
oval, mouth, eye_a, eye_b = loops
print("//! MediaPipe's face-mesh topology (Apache-2.0, the `mediapipe` 0.10.14 wheel's")
print("//! `FACEMESH_TESSELATION`), made by `tools/mediapipe_triangles.py`: do not edit.")
print()
print("/// The mesh's 852 triangles (landmark indices); the eyes and the mouth's opening are holes.")
print("pub const TRIANGLES: [[u16; 3]; 852] = [")
for t in tris:
    print(f"    [{t[0]}, {t[1]}, {t[2]}],")
print("];")
for name, doc, loop in [
    ("OVAL", "The face oval, the mesh's outer boundary, in order round the face.", oval),
    ("EYE_A", "One eye's opening (a hole of the mesh), in order round it.", eye_a),
    ("EYE_B", "The other eye's opening, in order round it.", eye_b),
]:
    print()
    print(f"/// {doc}")
    print(f"pub const {name}: [u16; {len(loop)}] = {loop};")
