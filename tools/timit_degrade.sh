#!/bin/sh
# Degraded copies of a TIMIT-layout directory for `mouthsync bench-timit`: the sentences
# band-limited to a telephone's 8 kHz rate, through a 64 kbit/s MP3 (files, so that the
# encoder's delay is recorded and removed), or with white Gaussian noise 20 dB below the
# recording's RMS (seeded by the file's name: the same every run).
# Labels and texts are copied. Needs sox and ffmpeg (dev-time).
#   tools/timit_degrade.sh SRC OUT          # makes OUT/tel, OUT/mp3, OUT/noise20
set -eu
src=${1:?usage: tools/timit_degrade.sh SRC OUT}
out=${2:?usage: tools/timit_degrade.sh SRC OUT}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for cond in tel mp3 noise20; do
  for d in "$src"/*/; do
    ls "$d"/*.phn > /dev/null 2>&1 || continue
    s=$(basename "$d")
    mkdir -p "$out/$cond/$s"
    cp "$d"/*.phn "$d"/*.wrd "$d"/*.txt "$out/$cond/$s/"
    for w in "$d"/*.wav; do
      u=$(basename "$w")
      sox -D "$w" -b 16 "$tmp/c.wav"
      case $cond in
        tel) sox -D "$tmp/c.wav" -r 8000 "$tmp/t.wav" && sox -D "$tmp/t.wav" -r 16000 -b 16 "$out/$cond/$s/$u" ;;
        mp3) ffmpeg -y -loglevel quiet -i "$tmp/c.wav" -b:a 64k "$tmp/c.mp3" &&
             ffmpeg -y -loglevel quiet -i "$tmp/c.mp3" -ar 16000 -ac 1 -sample_fmt s16 "$out/$cond/$s/$u" ;;
        noise20) python3 - "$tmp/c.wav" "$out/$cond/$s/$u" "$s/$u" <<'PY'
import math, random, struct, sys, wave
src, dst, seed = sys.argv[1:4]
w = wave.open(src)
n = w.getnframes()
x = struct.unpack(f"<{n}h", w.readframes(n))
rms = math.sqrt(sum(v * v for v in x) / max(n, 1))
rng = random.Random(seed)  # white Gaussian noise 20 dB below the RMS, the same every run
sigma = rms * 10 ** (-20 / 20)
y = [max(-32768, min(32767, round(v + rng.gauss(0.0, sigma)))) for v in x]
o = wave.open(dst, "wb")
o.setnchannels(1); o.setsampwidth(2); o.setframerate(w.getframerate())
o.writeframes(struct.pack(f"<{n}h", *y))
o.close()
PY
          ;;
      esac
    done
  done
done
