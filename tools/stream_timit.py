#!/usr/bin/env python3
"""`mouthsync stream` over a TIMIT-layout directory, its cues written per sentence as Rhubarb TSV
for `mouthsync bench-timit --no-mouthsync --cues-dir OUT`.

    tools/stream_timit.py BIN DIR OUT            # each sentence its own stream
    tools/stream_timit.py BIN DIR OUT --joined   # all sentences joined into one stream

Needs sox (dev-time) to read the SPHERE file and to join the sentences.
"""
import glob, json, os, subprocess, sys, wave


def pcm16(path):
    return subprocess.run(['sox', path, '-t', 'raw', '-r', '16000', '-e', 'signed', '-b', '16',
                           '-c', '1', '-'], capture_output=True, check=True).stdout


def wav_bytes(raw):
    import io
    buf = io.BytesIO()
    w = wave.open(buf, 'wb')
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(16000); w.writeframes(raw); w.close()
    return buf.getvalue()


def stream(binary, raw):
    out = subprocess.run([binary, 'stream'], input=wav_bytes(raw), capture_output=True, check=True)
    return [json.loads(l) for l in out.stdout.decode().splitlines()]


def write_cues(path, frames, t0, dur):
    prev = None
    with open(path, 'w') as o:
        for d in frames:
            t = d['time'] - t0
            if t < -1e-9 or t >= dur:
                continue
            if d['shape'] != prev:
                o.write(f"{t:.2f}\t{d['shape']}\n")
                prev = d['shape']


def main():
    binary, root, out = sys.argv[1:4]
    joined = '--joined' in sys.argv[4:]
    os.makedirs(out, exist_ok=True)
    files = sorted(glob.glob(os.path.join(root, '*', '*.wav')))
    name = lambda f: f"{os.path.basename(os.path.dirname(f))}_{os.path.basename(f)[:-4]}.tsv"
    if not joined:
        for f in files:
            raw = pcm16(f)
            write_cues(os.path.join(out, name(f)), stream(binary, raw), 0.0, len(raw) / 32000)
        return
    raws = [pcm16(f) for f in files]
    frames = stream(binary, b''.join(raws))
    t0 = 0.0
    for f, raw in zip(files, raws):
        write_cues(os.path.join(out, name(f)), frames, t0, len(raw) / 32000)
        t0 += len(raw) / 32000


if __name__ == '__main__':
    main()
