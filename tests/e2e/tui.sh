#!/bin/sh
# tui.sh - the workbench end to end, in a real terminal (tmux): start at
# 80x24 in a UTF-8 locale, change the defect length to 1.0 mm, run, read the
# new readouts off the screen, export, shrink to 60x20 ("too small") and back,
# quit, then check the terminal was restored and the exported files are valid.
# Env: BS_BIN (the binary), BS_SRCDIR (the source tree).  Needs tmux, python3.
set -u

BIN=${BS_BIN:-build/bearingsim}
SRC=${BS_SRCDIR:-.}
command -v tmux >/dev/null 2>&1 || { echo "tmux is not installed"; exit 1; }
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac

T="tmux -L bstest$$ -f /dev/null"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bs_e2e_tui.XXXXXX")
cleanup() {
	$T kill-server >/dev/null 2>&1
	rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

screen() { $T capture-pane -p -t bs 2>/dev/null; }

fail() {
	echo "FAIL: $*"
	echo "--- screen ---"
	screen
	exit 1
}

# wait_for PATTERN [SECONDS]: until the screen matches (grep -E).
wait_for() {
	n=0
	lim=$(( ${2:-10} * 10 ))
	while ! screen | grep -Eq -- "$1"; do
		n=$((n + 1))
		[ $n -ge $lim ] && fail "timed out waiting for /$1/"
		sleep 0.1
	done
}

# readout LABEL: the number after LABEL in the readouts panel (left of the │).
readout() {
	screen | grep -E "^$1 " | head -1 | sed 's/│.*//' |
		sed "s/^$1//" | grep -Eo -- '-?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?' | head -1
}

# The pane runs the workbench, then reports how it ended and keeps the pane.
$T new-session -d -s bs -x 80 -y 24 \
	"env TERM=screen LC_ALL=C.UTF-8 BEARINGSIM_DATADIR='$SRC' '$BIN' tui; echo TUI-EXIT=\$?; sleep 120" ||
	fail "cannot start tmux"

wait_for 'run done' 20
wait_for 'PTP of y'
[ "$($T display -p -t bs '#{alternate_on}')" = 1 ] || fail "not on the alternate screen"
before=$(readout 'PTP of y')
echo "PTP of y before: $before"

# The Defect panel is open on "shape"; the next field is the length.
$T send-keys -t bs Down
sleep 0.2
$T send-keys -t bs -l '1.0'
wait_for 'Enter applies'
$T send-keys -t bs Enter
wait_for 'defect.length_mm = 1 mm'
screen | grep -Eq '^.length +1 mm' || fail "the form does not show length 1 mm"
$T send-keys -t bs r
wait_for 'run done' 20
after=$(readout 'PTP of y')
echo "PTP of y after:  $after"
[ -n "$after" ] && [ "$after" != "$before" ] || fail "the readouts did not change"
for m in 'PTP of y' 'PTP of ÿ' 'RMS of ÿ' 'crest factor' 'kurtosis' 'envelope @ORDF'; do
	v=$(readout "$m")
	echo "$m = $v"
	echo "$v" | grep -Eq '^-?[0-9.]+(e[-+]?[0-9]+)?$' || fail "no number for $m"
done
screen | grep -q 'BPFO 102.99' || fail "fault frequencies missing"

# Export into a folder of our own.
$T send-keys -t bs x
wait_for 'Export into folder'
$T send-keys -t bs C-u
$T send-keys -t bs -l "$tmp/out"
$T send-keys -t bs Enter
wait_for 'exported [0-9]+ files to' 30

# Too small, then back.
$T resize-window -t bs -x 60 -y 20
wait_for 'too small'
$T resize-window -t bs -x 80 -y 24
wait_for 'PTP of y'
screen | grep -q 'too small' && fail "still says too small at 80x24"
screen | grep -Eq '^.length +1 mm' || fail "the state was lost on resize"

# Quit and look at the terminal.
$T send-keys -t bs q
wait_for 'TUI-EXIT=0'
[ "$($T display -p -t bs '#{alternate_on}')" = 0 ] || fail "alternate screen left on"
screen | grep -q 'Readouts' && fail "the workbench is still on the screen"

# The exported files.
[ -s "$tmp/out/bearingsim.json" ] || fail "no metrics JSON"
/usr/bin/python3 -m json.tool "$tmp/out/bearingsim.json" >/dev/null || fail "JSON does not parse"
/usr/bin/python3 - "$tmp/out/bearingsim.json" <<'PY' || fail "JSON has the wrong run"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["scenario"]["defect"]["length_mm"] - 1.0) < 1e-9, d["scenario"]["defect"]
assert d["metrics"]["y_ptp"] > 0
PY
npng=0
for f in "$tmp"/out/*.png; do
	[ -e "$f" ] || continue
	[ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f is not a PNG"
	npng=$((npng + 1))
done
[ $npng -ge 1 ] || fail "no PNG figures exported"
for f in "$tmp"/out/*.pdf; do
	[ -e "$f" ] || fail "no PDF figures exported"
	[ "$(head -c 5 "$f")" = "%PDF-" ] || fail "$f is not a PDF"
done
echo "PASS: tui e2e ($npng PNG files)"
exit 0
