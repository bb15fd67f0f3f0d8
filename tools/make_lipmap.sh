#!/bin/sh
# Rebuilds crates/enrol/assets/lipmap.bin, the map from the bundled model's visual parameters to
# face-mesh landmark displacements, from GRID s1 (CC BY 4.0): the model's real and estimated
# parameters of 200 training and 40 held-out utterances, the mesh tracked on their videos, a
# ridge fit, checked on the held-out ones. About 6 min on two cores.
set -e
CORPUS=${1:-../shared/corpus/grid-s1}
TMP=${TMPDIR:-/tmp}/lipmap.$$
mkdir -p "$TMP"
cargo run --release --example enrol_params -- "$CORPUS" "$TMP/train.tsv" train 200
cargo run --release --example enrol_params -- "$CORPUS" "$TMP/dev.tsv" dev 40
cargo run --release -p mouthsync-enrol --example fit_lipmap -- \
    "$CORPUS" "$TMP/train.tsv" "$TMP/dev.tsv" crates/enrol/assets/lipmap.bin
rm -r "$TMP"
