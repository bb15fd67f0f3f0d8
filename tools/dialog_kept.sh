#!/bin/sh
# Whether `cues --dialog` keeps a recording's own text and sets another's aside, counted from
# the "does not fit" warning.
#   tools/dialog_kept.sh BIN tts DIR          # DIR from tools/tts_harvard.sh; other = 10 on
#   tools/dialog_kept.sh BIN grid CORPUS IDS SHIFT   # GRID: other = the id SHIFT places on
set -eu
bin=$1
mode=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
kept=0; aside=0; n=0
check() { # AUDIO OWN_TEXT_FILE OTHER_TEXT_FILE
  "$bin" cues "$1" --dialog "$2" -o "$tmp/c.tsv" 2> "$tmp/e1"
  grep -q 'does not fit' "$tmp/e1" || kept=$((kept + 1))
  "$bin" cues "$1" --dialog "$3" -o "$tmp/c.tsv" 2> "$tmp/e2"
  grep -q 'does not fit' "$tmp/e2" && aside=$((aside + 1))
  n=$((n + 1))
}
case $mode in
  tts)
    dir=$3
    total=$(wc -l < "$dir/sentences.txt")
    for wav in "$dir"/*_*.wav; do
      i=$(basename "$wav" .wav); i=${i##*_}
      j=$(( (i + 9) % total + 1 ))
      sed -n "${i}p" "$dir/sentences.txt" > "$tmp/own.txt"
      sed -n "${j}p" "$dir/sentences.txt" > "$tmp/other.txt"
      check "$wav" "$tmp/own.txt" "$tmp/other.txt"
    done ;;
  grid)
    corpus=$3; ids=$4; shift_by=$5
    total=$(wc -l < "$ids")
    i=0
    for id in $(cat "$ids"); do
      i=$((i + 1)); j=$(( (i + shift_by - 1) % total + 1 ))
      other=$(sed -n "${j}p" "$ids")
      [ "$other" = "$id" ] && continue
      words() { awk '$3 != "sil" && $3 != "sp" { printf "%s ", $3 }' "$corpus/align/$1.align"; }
      words "$id" > "$tmp/own.txt"; words "$other" > "$tmp/other.txt"
      check "$corpus/audio/$id.flac" "$tmp/own.txt" "$tmp/other.txt"
    done ;;
  *) echo "mode: tts or grid" >&2; exit 2 ;;
esac
echo "own text kept $kept/$n, another's set aside $aside/$n"
