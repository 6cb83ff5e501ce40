#!/bin/sh
# make-run.sh BIN - what `make run` shows: the built-in default scenario,
# then the paper's three published cases beside the published values.
set -eu
bin=$1
src=$(dirname "$0")/..

if [ -t 1 ] && [ -z "${NO_COLOR:-}" ]; then bold=$(printf '\033[1m') plain=$(printf '\033[0m')
else bold="" plain=""; fi
section() { printf '\n%s== %s%s\n\n' "$bold" "$1" "$plain"; }

section "The built-in default scenario (bearingsim run)"
"$bin" run --quiet

for case in normal rectangular-0.5mm halfsine-0.5mm; do
	section "Paper case: examples/paper/$case.cfg"
	"$bin" run --quiet "$src/examples/paper/$case.cfg" | sed -n '/^Defect/p;/^Readouts/,$p'
done
