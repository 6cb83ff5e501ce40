#!/bin/sh
# make-run.sh BIN - what `make run` shows: the built-in default scenario,
# the paper's three published cases beside the published values, and the
# defect-length study with an ensemble per point; the report and comparison
# figures of the paper go to ./figures (PNG and PDF, light and print themes).
set -eu
bin=$1
src=$(dirname "$0")/..
out=figures

if [ -t 1 ] && [ -z "${NO_COLOR:-}" ]; then bold=$(printf '\033[1m') plain=$(printf '\033[0m')
else bold="" plain=""; fi
section() { printf '\n%s== %s%s\n\n' "$bold" "$1" "$plain"; }

section "The built-in default scenario (bearingsim run)"
"$bin" run --quiet

mkdir -p "$out/light" "$out/print"
for case in normal rectangular-0.5mm halfsine-0.5mm; do
	section "Paper case: examples/paper/$case.cfg"
	"$bin" run --quiet "$src/examples/paper/$case.cfg" --figures "$out/light" --format png,pdf |
		sed -n '/^Defect/p;/^Readouts/,$p'
	"$bin" run --quiet "$src/examples/paper/$case.cfg" --figures "$out/print" --format png,pdf \
		--theme print > /dev/null
done

# The paper's Figures 9-10: the three cases overlaid.
for theme in light print; do
	for kind in waveform envelope spectrum; do
		"$bin" plot "$kind" "$src/examples/paper/normal.cfg" \
			--compare "$src/examples/paper/rectangular-0.5mm.cfg" \
			--compare "$src/examples/paper/halfsine-0.5mm.cfg" \
			--label normal --label rectangular --label half-sine \
			--theme "$theme" -o "$out/$theme/compare-$kind.pdf" --quiet
		"$bin" plot "$kind" "$src/examples/paper/normal.cfg" \
			--compare "$src/examples/paper/rectangular-0.5mm.cfg" \
			--compare "$src/examples/paper/halfsine-0.5mm.cfg" \
			--label normal --label rectangular --label half-sine \
			--theme "$theme" -o "$out/$theme/compare-$kind.png" --quiet
	done
done

section "The paper's defect-length study (examples/paper/length-study.cfg), 8 members per point"
"$bin" sweep --quiet "$src/examples/paper/length-study.cfg" --ensemble 8 \
	--figures "$out/light" --format png,pdf --csv "$out/length-study.csv"

section "Figures"
echo "The paper's figures are in $out/light and $out/print, PNG and PDF:"
echo "  Figs. 6-8   {normal,rectangular-0.5mm,halfsine-0.5mm}-report  (and -orbit, -waveform, -spectrum, -envelope)"
echo "  Figs. 9-10  compare-waveform, compare-spectrum, compare-envelope"
echo "  Figs. 11-13 sweep-envelope-rectangular, sweep-envelope-halfsine, sweep-metrics (light only)"
echo "  ($(ls "$out/light" "$out/print" | grep -c '\.pdf$') PDF and $(ls "$out/light" "$out/print" | grep -c '\.png$') PNG files; the study's table is $out/length-study.csv)"
