#!/bin/sh
# run-tests.sh RESULTS BIN TEST... - run the cmocka binaries, then every
# tests/e2e/*.sh, one at a time; a log and a pass/fail record per test go to
# RESULTS, and the last line is "tests: N passed, N failed".
set -u
results=$1 bin=$2
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$results"
rm -f "$results"/*.res "$results"/*.log
export BS_SRCDIR="$src" BS_BIN="$bin"

record() { # name status log
	if [ "$2" -eq 0 ]; then echo "PASS $1"; echo "$1 pass" > "$results/$1.res"
	else echo "FAIL $1 (exit $2)"; sed 's/^/    /' "$3"; echo "$1 fail" > "$results/$1.res"; fi
}

for t in "$@"; do
	n=$(basename "$t")
	"$t" > "$results/$n.log" 2>&1
	record "$n" $? "$results/$n.log"
	grep -aE '^\[  (PASSED|FAILED)' "$results/$n.log" | sed 's/^/    /'
done
for t in "$src"/tests/e2e/*.sh; do
	[ -e "$t" ] && [ -z "${BS_NO_E2E:-}" ] || continue
	n=e2e_$(basename "$t" .sh)
	sh "$t" > "$results/$n.log" 2>&1
	record "$n" $? "$results/$n.log"
done
sh "$src/tools/summary.sh" "$results"
