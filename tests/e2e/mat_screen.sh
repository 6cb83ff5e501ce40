#!/bin/sh
# A crafted .mat whose headers claim 2 GB in 3 KB (issue: libmatio allocated
# and touched what they claim) fails with exit 2 and a message naming the
# file, the variable and its declared size, within 400 MB of address space:
# refused from its headers, not by running out of memory.  A CWRU record
# still analyses under the same limit.
set -u
. "$(dirname "$0")/lib/checks.sh"

# One v5 file per case: a matrix claiming 2 GiB plain, and the same inside a
# compressed element, each padded to 3000 bytes.
$py - "$tmp" <<'PY'
import struct, sys, zlib
def sub(t, data, declared=None):
    b = struct.pack('<II', t, len(data) if declared is None else declared) + data
    return b + b'\0' * (-len(b) % 8)
body = (sub(6, struct.pack('<II', 6, 0)) + sub(5, struct.pack('<ii', 1, 268435455)) +
        sub(1, b'X001_DE_time') + sub(9, b'\1' * 2800, 0x7fffffc0))
matrix = struct.pack('<II', 14, 0x7ffffff8) + body
head = b'MATLAB 5.0 MAT-file, crafted'.ljust(116) + b'\0' * 8 + b'\x00\x01IM'
z = zlib.compress(matrix)
for name, data in (('plain', head + matrix), ('packed', head + struct.pack('<II', 15, len(z)) + z)):
    open('%s/%s.mat' % (sys.argv[1], name), 'wb').write(data.ljust(3000, b'\0'))
PY

case "$(ldd "$bin" 2>/dev/null)" in *libasan*) vmem=unlimited ;; *) vmem=400000 ;; esac
for f in plain packed; do
	(ulimit -v $vmem; "$bin" analyze "$tmp/$f.mat" --fs 12000 > "$tmp/out" 2> "$tmp/err")
	st=$?
	if [ $st -eq 2 ] && grep -qF "$tmp/$f.mat: variable \"X001_DE_time\" (element 1 at byte 128)" "$tmp/err" &&
	   grep -q "2147483[0-9]* bytes" "$tmp/err"
	then ok "crafted $f .mat refused from its headers under ulimit -v $vmem"
	else bad "crafted $f .mat: exit $st: $(cat "$tmp/err")"; fi
done
if (ulimit -v $vmem; "$bin" analyze "$src/tests/data/cwru130_de_1s.mat" --fs 12000 --preset cwru-6205) |
	grep -q "^Diagnosis  outer-race fault: BPFO"
then ok "record 130 still analysed under ulimit -v $vmem"; else bad "record 130 under ulimit -v $vmem"; fi

checks_done mat_screen
