#!/usr/bin/env bash
# The speed benchmark of docs/results.md ("Speed"): whole-process wall time (median of RUNS) and
# peak resident memory of the verbs a user times, on the inputs the results page names. A
# development script: it needs the corpus beside the checkout (or CORPUS=...), GNU time at
# /usr/bin/time and taskset; the tests do not run it.
#
#   tools/bench_speed.sh [RUNS]        # default 5 runs a row (the 20-minute row runs once)
#   BIN=/tmp/mouthsync-x tools/bench_speed.sh [RUNS]   # another build of the binary
#
# Rows: `animate` of the 3 s example on one core; `animate` of 59.6 s (20 dev utterances) and of
# 20 minutes (the first 400 sorted ids) on all cores; `cues` of 59.6 s on one core; the
# inversion stage alone of 59.6 s on one core (what `animate --verbose` reports as inversion).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-5}
CORPUS=${CORPUS:-../shared/corpus/grid-s1}
WORK=${WORK:-$(mktemp -d)}
mkdir -p "$WORK"
BIN=${BIN:-target/release/mouthsync}

if [ "$BIN" = target/release/mouthsync ]; then
  cargo build --release --quiet --bin mouthsync --example join_audio
else
  cargo build --release --quiet --example join_audio
fi
if [ ! -s "$WORK/long60.wav" ]; then
  LC_ALL=C sort "$CORPUS/ids.txt" | awk 'NR%10==0' | sed -n '1~4p' | head -20 \
    | sed "s#^#$CORPUS/audio/#; s#\$#.flac#" > "$WORK/long60.lst"
  target/release/examples/join_audio "$WORK/long60.wav" $(cat "$WORK/long60.lst") 2>/dev/null
fi
if [ ! -s "$WORK/long20.wav" ]; then
  LC_ALL=C sort "$CORPUS/ids.txt" | head -400 | sed "s#^#$CORPUS/audio/#; s#\$#.flac#" \
    > "$WORK/long20.lst"
  target/release/examples/join_audio "$WORK/long20.wav" $(cat "$WORK/long20.lst") 2>/dev/null
fi

median() { sort -n | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }

# row NAME SECONDS_OF_SPEECH RUNS COMMAND...: the median wall time and the largest peak RSS.
row() {
  local name=$1 speech=$2 runs=$3; shift 3
  local walls="" peak=0
  for _ in $(seq "$runs"); do
    local out
    /usr/bin/time -o "$WORK/time.txt" -f "%e %M" "$@" >/dev/null 2>&1
    out=$(tail -1 "$WORK/time.txt")
    walls+="${out% *}"$'\n'
    peak=$(( ${out#* } > peak ? ${out#* } : peak ))
  done
  local m
  m=$(printf '%s' "$walls" | median)
  printf '| %s | %d | %.2f s | %.0f× | %d MB |\n' "$name" "$runs" "$m" \
    "$(echo "$speech / $m" | bc -l)" $(( peak / 1024 ))
}

echo "| run | runs | median wall | × real time | peak RSS |"
echo "|---|---|---|---|---|"
row '`animate` 3 s example, one core' 2.995 "$RUNS" \
  taskset -c 0 "$BIN" animate examples/bbas3a.flac -o "$WORK/a3.mp4"
row '`animate` 59.6 s, all cores' 59.56 "$RUNS" "$BIN" animate "$WORK/long60.wav" -o "$WORK/a60.mp4"
row '`animate` 20 min, all cores' 1191.17 1 "$BIN" animate "$WORK/long20.wav" -o "$WORK/a20.mp4"
row '`cues` 59.6 s, one core' 59.56 "$RUNS" \
  taskset -c 0 "$BIN" cues "$WORK/long60.wav" -o "$WORK/c60.tsv"

# The inversion stage alone (DBNI with the shipped model), from `animate --verbose`.
inv=""
for _ in $(seq "$RUNS"); do
  inv+=$(taskset -c 0 "$BIN" animate --verbose "$WORK/long60.wav" -o "$WORK/i60.mp4" 2>&1 >/dev/null \
    | sed -n 's/.*inversion \([0-9.]*\) s.*/\1/p')$'\n'
done
m=$(printf '%s' "$inv" | median)
printf '| inversion alone (DBNI) 59.6 s, one core | %d | %.2f s | %.0f× | |\n' "$RUNS" "$m" \
  "$(echo "59.56 / $m" | bc -l)"
echo "inputs and outputs in $WORK" >&2
