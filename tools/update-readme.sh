#!/bin/sh
# update-readme.sh BIN - regenerate README.md's parameter table from the
# parameter table itself (bearingsim params --markdown).
set -eu
bin=$1
readme=$(dirname "$0")/../README.md
tmp=$(mktemp)
"$bin" params --markdown > "$tmp.table"
awk -v table="$tmp.table" '
	/<!-- params:end -->/ { while ((getline line < table) > 0) print line; skip = 0 }
	!skip { print }
	/<!-- params:begin -->/ { skip = 1 }
' "$readme" > "$tmp"
mv "$tmp" "$readme"
rm -f "$tmp.table"
