#!/usr/bin/env bash
# Two builds of mouthsync timed against each other, alternating run by run so that the
# machine's drift falls on both alike: the one-file rows of tools/bench_speed.sh (3 s on one
# core, 59.6 s on all cores, `cues` of 59.6 s on one core, the inversion stage alone). A
# development script (GNU time, taskset); bench_speed.sh makes the inputs in WORK.
#
#   WORK=/tmp/bench tools/bench_ab.sh OLD_BINARY NEW_BINARY [RUNS]   # default 7 runs a row
#
# Prints every run's wall time, then each row's sorted times per binary.
set -euo pipefail
cd "$(dirname "$0")/.."
OLD=$1 NEW=$2 RUNS=${3:-7}
WORK=${WORK:?set WORK to the directory bench_speed.sh made its inputs in}
[ -s "$WORK/long60.wav" ] || { echo "no $WORK/long60.wav: run tools/bench_speed.sh first" >&2; exit 1; }
wall() { /usr/bin/time -o "$WORK/ab-time.txt" -f "%e" "$@" >/dev/null 2>&1; cat "$WORK/ab-time.txt"; }
inversion() {
  taskset -c 0 "$1" animate --verbose "$WORK/long60.wav" -o "$WORK/ab-i60.mp4" 2>&1 >/dev/null \
    | sed -n 's/.*inversion \([0-9.]*\) s.*/\1/p'
}
log="$WORK/ab.log"
: > "$log"
for row in a3 a60 cues inversion; do
  for _ in $(seq "$RUNS"); do
    for which in old new; do
      bin=$OLD; [ "$which" = new ] && bin=$NEW
      case $row in
        a3) v=$(wall taskset -c 0 "$bin" animate examples/bbas3a.flac -o "$WORK/ab-a3-$which.mp4") ;;
        a60) v=$(wall "$bin" animate "$WORK/long60.wav" -o "$WORK/ab-a60-$which.mp4") ;;
        cues) v=$(wall taskset -c 0 "$bin" cues "$WORK/long60.wav" -o "$WORK/ab-c60-$which.tsv") ;;
        inversion) v=$(inversion "$bin") ;;
      esac
      echo "$row $which $v" | tee -a "$log"
    done
  done
done
for row in a3 a60 cues inversion; do
  for which in old new; do
    echo "$row $which: $(awk -v r="$row" -v w="$which" '$1 == r && $2 == w {print $3}' "$log" | sort -n | tr '\n' ' ')"
  done
done
