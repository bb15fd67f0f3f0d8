#!/usr/bin/env bash
# The whole evaluation, run before a release: the test files whose default run is a slice of an
# evaluation, run at full size (MOUTHSYNC_EVAL=full). The default suite (`cargo test --release
# --workspace`, what CI runs) runs each on its slice, with the same assertions and bounds
# measured at that size; this runs them on everything docs/results.md reports. It needs the
# corpus beside the checkout (../shared, or MOUTHSYNC_SHARED) and takes about 16 minutes on two
# cores after the build (docs/results.md, "Test time (issue 35)").
#
#   tools/evaluate.sh                  # every evaluation, full size
#   tools/evaluate.sh --test headline  # one of them (cargo test's own arguments)
#   tools/evaluate.sh -- --nocapture   # with the figures each prints
#
# The evaluation files are those that call `common::Size::from_env`; `tests/evaluation.rs`
# checks that this list is theirs.
set -euo pipefail
cd "$(dirname "$0")/.."
EVALUATIONS=(headline small_corpus memory dialog_long avsr_store)
targets=()
if [[ " $* " != *" --test "* ]]; then
  for t in "${EVALUATIONS[@]}"; do targets+=(--test "$t"); done
fi
MOUTHSYNC_EVAL=full exec cargo test --release "${targets[@]}" "$@"
