#!/bin/sh
# Synthetic voices with known phone timings for `examples/tts_check.rs`: festival's kal_diphone
# (male) and cmu_us_slt_arctic_hts (female) voices say Harvard sentences lists 1–2 (IEEE 1969,
# public domain); each NAME.wav gets festival's own segment file NAME.segs beside it.
# Needs Debian's festival, festvox-kallpc16k and festvox-us-slt-hts (dev-time only).
#   tools/tts_harvard.sh DIR
set -eu
dir=${1:?usage: tools/tts_harvard.sh DIR}
mkdir -p "$dir"
cd "$dir"
cat > sentences.txt <<'TXT'
The birch canoe slid on the smooth planks.
Glue the sheet to the dark blue background.
It's easy to tell the depth of a well.
These days a chicken leg is a rare dish.
Rice is often served in round bowls.
The juice of lemons makes fine punch.
The box was thrown beside the parked truck.
The hogs were fed chopped corn and garbage.
Four hours of steady work faced us.
A large size in stockings is hard to sell.
The boy was there when the sun rose.
A rod is used to catch pink salmon.
The source of the huge river is the clear spring.
Kick the ball straight and follow through.
Help the woman get back to her feet.
A pot of tea helps to pass the evening.
Smoky fires lack flame and heat.
The soft cushion broke the man's fall.
The salt breeze came across from the sea.
The girl at the booth sold fifty bonds.
TXT
for pair in kal:kal_diphone slt:cmu_us_slt_arctic_hts; do
  short=${pair%%:*}
  voice=${pair#*:}
  n=0
  {
    echo "(voice_$voice)"
    while IFS= read -r line; do
      n=$((n + 1))
      echo "(set! u (utt.synth (Utterance Text \"$line\")))"
      echo "(utt.save.wave u \"${short}_$n.wav\" 'riff)(utt.save.segs u \"${short}_$n.segs\")"
    done < sentences.txt
  } > "gen_$short.scm"
  festival -b "gen_$short.scm"
done
