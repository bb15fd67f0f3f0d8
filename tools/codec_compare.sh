#!/usr/bin/env bash
# The MP4s of two or more builds of mouthsync side by side: file size and PSNR (ffmpeg's `psnr`
# filter, Y U V and average) of each against the rendered frames themselves (`animate --frames`,
# PNG), for the 3 s example and for 59.6 s of dev speech (tools/bench_speed.sh makes it in WORK).
# A development script for a change of the codec build: it needs ffmpeg; the tests do not run it.
#
#   WORK=/tmp/bench tools/codec_compare.sh BINARY...
set -euo pipefail
cd "$(dirname "$0")/.."
WORK=${WORK:?set WORK to the directory bench_speed.sh made its inputs in}
[ -s "$WORK/long60.wav" ] || { echo "no $WORK/long60.wav: run tools/bench_speed.sh first" >&2; exit 1; }
echo "| input | binary | MP4 bytes | PSNR Y | U | V | average |"
echo "|---|---|---|---|---|---|---|"
for input in examples/bbas3a.flac "$WORK/long60.wav"; do
  name=$(basename "$input" | sed 's/\..*//')
  # The frames do not depend on the encoder: the first binary's are the reference for all.
  frames="$WORK/cmp-$name-frames"
  rm -rf "$frames"
  "$1" animate "$input" --frames -o "$frames" 2>/dev/null
  for bin in "$@"; do
    out="$WORK/cmp-$name-$(basename "$bin").mp4"
    "$bin" animate "$input" -o "$out" 2>/dev/null
    psnr=$(ffmpeg -nostats -i "$out" -framerate 25 -i "$frames/frame_%05d.png" \
      -lavfi "[0:v][1:v]psnr" -f null - 2>&1 | sed -n 's/.*PSNR y:\([0-9.]*\) u:\([0-9.]*\) v:\([0-9.]*\) average:\([0-9.]*\).*/\1 | \2 | \3 | \4/p')
    echo "| $name | $(basename "$bin") | $(stat -c %s "$out") | $psnr |"
  done
done
