# checks.sh - sourced by the end-to-end scripts: the binary and source tree,
# a temporary folder removed on exit, and the ok / bad / expect_error checks
# whose counts `checks_done` reports as "NAME: N passed, N failed".
bin=${BS_BIN:-build/bearingsim}
src=${BS_SRCDIR:-.}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3
pass=0
fail=0

ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

# expect_error NAME STATUS FRAGMENT... -- ARGS...: run ARGS, check status and stderr.
expect_error() {
	name=$1 want=$2
	shift 2
	frags=""
	while [ "$1" != "--" ]; do frags="$frags
$1"; shift; done
	shift
	"$bin" "$@" > "$tmp/out" 2> "$tmp/err"
	st=$?
	if [ "$st" != "$want" ]; then bad "$name: exit $st, want $want: $(cat "$tmp/err")"; return; fi
	echo "$frags" | while IFS= read -r f; do
		[ -z "$f" ] && continue
		grep -qF -- "$f" "$tmp/err" || { echo "missing '$f' in: $(cat "$tmp/err")"; exit 1; }
	done || { bad "$name"; return; }
	ok "$name"
}

# checks_done NAME: the closing line, and the exit status of the script.
checks_done() {
	echo "$1: $pass passed, $fail failed"
	[ "$fail" -eq 0 ]
}
