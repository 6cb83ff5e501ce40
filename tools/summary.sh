#!/bin/sh
# summary.sh DIR - the closing line of `make test`: "N passed, N failed"
# over the *.res files the unit and e2e targets left in DIR; fails when any
# test failed or none ran.
dir=$1
pass=$(cat "$dir"/*.res 2>/dev/null | grep -c ' pass$')
fail=$(cat "$dir"/*.res 2>/dev/null | grep -c ' fail$')
if [ "$fail" -gt 0 ]; then
	echo "failed:"
	grep -l ' fail$' "$dir"/*.res | sed 's|.*/||; s|\.res$||; s|^|  |'
fi
echo "tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
